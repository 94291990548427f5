// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/devicekit/devicestream.h"

#include <QByteArray>
#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include <cstdint>
#include <optional>
#include <vector>

namespace quadrobot::devicekit {

/// One line of a recording (devicestream.h).
struct StreamChunk {
    enum class Kind { Open, Data, Lost, End };
    Kind kind = Kind::Data;
    std::int64_t ms = 0; ///< since the recording started
    QByteArray bytes;    ///< Data: what the transport delivered
    QString text;        ///< Open / Lost / End: the description or reason
};

/// A whole recording read back: header fields and chunks in time order.
struct StreamRecording {
    QString path;
    QString device;
    QString instance;
    QString transport;
    QString source;
    QString started; ///< ISO-8601 wall time the recording began
    std::vector<StreamChunk> chunks;
    int skippedLines = 0; ///< corrupt or truncated lines (a crash mid-write), left out

    /// Reads \a path. A bad header (not a recording, newer format, another device than
    /// \a expectedDevice when that is not empty) fails with *error "file:line:column: why";
    /// an unreadable line after the header is counted in skippedLines and left out.
    static std::optional<StreamRecording> load(const QString &path, const QString &expectedDevice,
                                               QString *error);
};

/// Plays a recording back as a virtual device: emits the transport events a device plugin
/// would have seen, in order, either at their recorded times or as fast as possible. The
/// plugin feeds them into its real decoders (ThinkGear parser, EyeTribe JSON splitter, HID
/// report decoder), so a session can be re-run after a software change and compared.
class StreamReplayer : public QObject {
    Q_OBJECT
public:
    explicit StreamReplayer(StreamRecording recording, QObject *parent = nullptr);
    ~StreamReplayer() override;

    /// Starts emitting from the first chunk (asynchronously, from the event loop).
    void start(ReplayTiming timing);
    void stop();
    bool isRunning() const { return m_running; }
    bool isFinished() const { return m_next >= m_recording.chunks.size() && !m_running; }
    const StreamRecording &recording() const { return m_recording; }

    /// In Fast mode, at most this many chunks are emitted per event-loop turn, so the UI
    /// (and timers such as a screen's) keep running during a long replay: about 1 ms of
    /// decoding per turn at the parsers' measured rates.
    static constexpr int kFastBatch = 256;

signals:
    void opened(const QString &description, qint64 ms);
    void dataReceived(const QByteArray &bytes, qint64 ms);
    void lost(const QString &reason, qint64 ms);
    /// Every chunk has been emitted; \a ms is the time of the last one.
    void finished(qint64 ms);

private:
    void pump();
    void emitChunk(const StreamChunk &chunk);

    StreamRecording m_recording;
    std::size_t m_next = 0;
    ReplayTiming m_timing = ReplayTiming::Original;
    QTimer m_timer;
    QElapsedTimer m_clock;
    bool m_running = false;
};

} // namespace quadrobot::devicekit
