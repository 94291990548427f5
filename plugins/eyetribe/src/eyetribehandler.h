// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gazefilter.h"
#include "quadrobot/devicekit/streamrecorder.h"
#include "quadrobot/devicekit/streamreplayer.h"
#include "quadrobot/plugin/icontrolhandler.h"
#include "trackerclient.h"

#include <spdlog/spdlog.h>

#include <memory>

namespace quadrobot::eyetribe {

/// The EyeTribe control handler (thesis 3.5.3): gaze frames from the Tracker Server become
/// cursorCoordinates() in window pixels; a blink (gaze lost briefly, then back) becomes
/// selectCurrent(). Dwell selection is left to the screens.
class EyeTribeHandler : public IControlHandler {
    Q_OBJECT
public:
    struct Params {
        TrackerClient::Params server;
        double smoothing = 0.3; ///< weight of the previous point, 0 = none (see GazeMapper)
        bool blinkSelect = true;
        /// Blink window (ms of lost gaze). 50 ms is under two frames at 30 Hz (a dropped
        /// frame is not a blink); 600 ms is longer than any involuntary blink, and longer
        /// gaps are the user looking away or resting the eyes.
        int blinkMinMs = 50;
        int blinkMaxMs = 600;
        /// ms without gaze before the user is told the tracker cannot see their eyes: well
        /// beyond the blink window, so a blink never flashes a warning.
        int noGazeWarningMs = 2000;
        devicekit::DeviceStreamOptions stream; ///< record the server's bytes, or replay them
    };

    explicit EyeTribeHandler(Params params, QObject *parent = nullptr);
    ~EyeTribeHandler() override;

    void start() override;
    void setScreenGeometry(const QRectF &window) override;

    /// One frame from the server (the client's signal lands here; tests may call it).
    void handleFrame(const GazeFrame &frame);

    TrackerClient &client() { return m_client; }
    int blinks() const { return m_blinks; }
    /// Frames flagged as tracked whose gaze point was exactly 0,0 (dropped).
    int nullPoints() const { return m_nullPoints; }

private:
    void updateHealth();
    void changeHealth(DeviceHealth health, const QString &message);
    void startReplay();

    Params m_params;
    TrackerClient m_client;
    GazeMapper m_mapper;
    BlinkDetector m_blink;
    bool m_eyesMissing = false;
    std::optional<qint64> m_untrackedSince; ///< tracker ms of the first frame without gaze
    int m_blinks = 0;
    int m_nullPoints = 0;
    std::unique_ptr<devicekit::StreamRecorder> m_recorder;
    std::unique_ptr<devicekit::StreamReplayer> m_replayer;
    std::shared_ptr<spdlog::logger> m_log;
};

} // namespace quadrobot::eyetribe
