// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QJsonObject>
#include <QPointF>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace quadrobot::eyetribe {

/// The EyeTribe Tracker Server API (EyeTribe documentation, "API Reference"): JSON
/// objects over TCP, default localhost:6555.
namespace api {
inline constexpr quint16 kDefaultPort = 6555;
inline constexpr int kStatusOk = 200;
inline constexpr int kCalibrationChange = 800;  ///< connected clients should re-read calibration
inline constexpr int kDisplayChange = 801;      ///< active screen changed
inline constexpr int kTrackerStateChange = 802; ///< device state changed: re-read trackerstate

/// Frame state bits (API "Frame Object").
inline constexpr int kStateGaze = 0x1; ///< calibrated, on-screen gaze coordinates valid
inline constexpr int kStateEyes = 0x2;
inline constexpr int kStatePresence = 0x4;
inline constexpr int kStateFail = 0x8;
inline constexpr int kStateLost = 0x10;

/// trackerstate values (API "Tracker State").
enum class TrackerState {
    Connected = 0,
    NotConnected = 1,
    BadFirmware = 2,
    NoUsb3 = 3,
    NoStream = 4,
};
QString describe(TrackerState state);

QByteArray setPush();
QByteArray heartbeat();
QByteArray get(const QStringList &values);
QByteArray calibrationStart(int pointCount);
QByteArray calibrationPointStart(int x, int y);
QByteArray calibrationPointEnd();
QByteArray calibrationAbort();
QByteArray calibrationClear();
} // namespace api

/// Splits a TCP byte stream into complete JSON objects. The server ends each object with a
/// newline, but the split is done on balanced braces (outside strings) so that objects
/// that arrive back to back or torn across reads are still found.
class JsonStreamSplitter {
public:
    /// Appends \a bytes; returns each complete top-level object's text.
    std::vector<QByteArray> feed(const QByteArray &bytes);
    /// Bytes dropped because they were outside any object or the object grew too large.
    int discarded() const { return m_discarded; }

    /// A frame is about 600 bytes, a 16-point calibration result a few kB; anything beyond
    /// 1 MiB is a broken stream, not a message.
    static constexpr qsizetype kMaxObjectBytes = 1 << 20;

private:
    QByteArray m_current;
    int m_depth = 0;
    bool m_inString = false;
    bool m_escape = false;
    int m_discarded = 0;
};

/// One server message (a reply or pushed data).
struct TrackerReply {
    QString category; ///< "tracker", "calibration", "heartbeat"
    QString request;  ///< "get", "set", "start", ... (may be empty for pushed frames)
    int statusCode = 0;
    QJsonObject values;

    QString statusMessage() const;
    static std::optional<TrackerReply> parse(const QByteArray &json, QString *error);
};

/// One gaze frame (API "Frame Object"); coordinates in screen pixels, time in tracker ms.
struct GazeFrame {
    qint64 timeMs = 0;
    QString timestamp;
    int state = 0;
    bool fixated = false;
    QPointF raw;
    QPointF avg;       ///< the server's smoothed gaze point
    QPointF leftPupil; ///< normalized 0..1 pupil centre
    QPointF rightPupil;
    double leftPupilSize = 0;
    double rightPupilSize = 0;

    bool gazeTracked() const { return (state & api::kStateGaze) != 0; }
    /// Reads values.frame; nullopt when the object is not a frame.
    static std::optional<GazeFrame> fromValues(const QJsonObject &values);
};

/// Per-point and overall quality from the final pointend (API "calibresult").
struct CalibrationResult {
    bool success = false;
    double degrees = 0; ///< mean accuracy error, degrees of visual angle
    double degreesLeft = 0;
    double degreesRight = 0;
    struct Point {
        int state = 0; ///< 0 no data (resample), 1 questionable, 2 valid
        QPointF target;
        QPointF meanEstimate;
        double accuracyDegrees = 0;
        double meanErrorPixels = 0;
    };
    std::vector<Point> points;

    static std::optional<CalibrationResult> fromJson(const QJsonObject &calibresult);
    /// "good (0.62°)", "moderate (0.85°)", ...: the EyeTribe UI's star-rating thresholds.
    QString quality() const;
};

} // namespace quadrobot::eyetribe
