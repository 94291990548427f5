// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "mindwavecommands.h"
#include "quadrobot/devicekit/backoff.h"
#include "quadrobot/devicekit/streamrecorder.h"
#include "quadrobot/devicekit/streamreplayer.h"
#include "quadrobot/plugin/icontrolhandler.h"
#include "seriallink.h"
#include "thinkgearparser.h"

#include <QElapsedTimer>
#include <QTimer>

#include <spdlog/spdlog.h>

#include <memory>
#include <optional>

namespace quadrobot::mindwave {

/// The MindWave control handler (thesis 3.5.2): a serial port carrying the ThinkGear
/// stream, the parser, and the attention/meditation command logic. Reports its health
/// (port missing, no data, poor signal, dongle status) and reopens the port with back-off.
class MindWaveHandler : public IControlHandler {
    Q_OBJECT
public:
    enum class DongleMode { Auto, On, Off };
    struct Params {
        QString port = QStringLiteral("/dev/ttyUSB0");
        int baud = 57600; ///< bits/s: 115200 USB dongle, 57600 or 9600 TGAM/Bluetooth
        DongleMode dongle = DongleMode::Auto; ///< Auto: a dongle iff baud == 115200
        MindWaveCommandLogic::Params commands;
        /// ms without any byte before the headset counts as lost. The headset sends 512 raw
        /// samples a second; 3 s of silence is never a pause in a working stream.
        int dataTimeoutMs = 3000;
        int backoffInitialMs = devicekit::Backoff::kInitialMs;
        int backoffMaximumMs = devicekit::Backoff::kMaximumMs;
        devicekit::DeviceStreamOptions stream; ///< record the bytes, or replay a recording
    };

    /// The dongle's "auto-connect to any headset" command byte.
    static constexpr char kDongleAutoConnect = static_cast<char>(0xC2);

    explicit MindWaveHandler(Params params, QObject *parent = nullptr);
    ~MindWaveHandler() override;

    void start() override;

    /// Feeds received bytes through parser and command logic (thesis handleMessage()).
    void handleBytes(QByteArrayView bytes);

    const ThinkGearStats &parserStats() const { return m_parser.stats(); }
    bool usesDongle() const;
    const Params &params() const { return m_params; }

private:
    void tryOpen();
    void scheduleReconnect(DeviceHealth health, const QString &why);
    void handlePacket(const ThinkGearPacket &packet);
    void handleDongleStatus(const ThinkGearPacket &packet);
    void updateSignalHealth(int poorSignal);
    void changeHealth(DeviceHealth health, const QString &message);
    void startReplay();

    Params m_params;
    SerialLink m_link;
    ThinkGearParser m_parser;
    MindWaveCommandLogic m_logic;
    devicekit::Backoff m_backoff;
    QTimer m_reconnectTimer;
    QTimer m_dataWatchdog;
    QTimer m_dongleRetryTimer;
    QElapsedTimer m_clock;
    std::vector<ThinkGearPacket> m_packets;
    bool m_headsetSeen = false;
    std::unique_ptr<devicekit::StreamRecorder> m_recorder;
    std::unique_ptr<devicekit::StreamReplayer> m_replayer;
    std::optional<qint64> m_replayMs; ///< while replaying: the recorded time of the bytes
    std::shared_ptr<spdlog::logger> m_log;
};

} // namespace quadrobot::mindwave
