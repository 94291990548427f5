// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "hidreader.h"
#include "hidreport.h"
#include "quadrobot/devicekit/streamrecorder.h"
#include "quadrobot/devicekit/streamreplayer.h"
#include "quadrobot/plugin/icontrolhandler.h"
#include "sippuffstatemachine.h"

#include <QTimer>

#include <spdlog/spdlog.h>

#include <memory>
#include <optional>

namespace quadrobot::sippuff {

/// The Sip/Puff control handler (thesis 3.5.1): HID reports from a worker thread, decoded
/// into sips and puffs, counted by the fig. 3.5 state machine, issued as commands.
class SipPuffHandler : public IControlHandler {
    Q_OBJECT
public:
    struct Params {
        HidDeviceMatch match;
        HidButtonLayout layout;
        CommandTable table = CommandTable::defaults();
        SipPuffTiming timing;
        int backoffInitialMs = devicekit::Backoff::kInitialMs;
        int backoffMaximumMs = devicekit::Backoff::kMaximumMs;
        devicekit::DeviceStreamOptions stream; ///< record the reports, or replay a recording
    };

    SipPuffHandler(Params params, std::shared_ptr<IHidBackend> backend, QObject *parent = nullptr);
    ~SipPuffHandler() override;

    void start() override;
    /// Stops the worker thread (also done by the destructor).
    void stop();

    /// One input report that arrived at \a timeMs (monotonicMs()); the reader's queued
    /// signal lands here, tests and the benchmark may call it directly.
    void handleReport(const QByteArray &report, qint64 timeMs);

    const SipPuffStateMachine &stateMachine() const { return *m_machine; }

private:
    void issue(const std::vector<CommandType> &commands);
    void armQuietTimer();
    void changeHealth(DeviceHealth health, const QString &message);
    /// Forgets a half-finished press (device gone): its release will never be reported.
    void forgetInput();
    void startRecording();
    void startReplay();

    Params m_params;
    std::shared_ptr<IHidBackend> m_backend;
    HidReader m_reader;
    HidReportDecoder m_decoder;
    std::optional<SipPuffStateMachine> m_machine;
    QTimer m_quietTimer;
    QStringList m_lastCandidates;
    std::unique_ptr<devicekit::StreamRecorder> m_recorder;
    std::unique_ptr<devicekit::StreamReplayer> m_replayer;
    bool m_replayFast = false;       ///< fast replay: the recorded clock drives the quiet time
    std::int64_t m_replayBaseMs = 0; ///< monotonicMs() at the start of a replay
    std::shared_ptr<spdlog::logger> m_log;
};

} // namespace quadrobot::sippuff
