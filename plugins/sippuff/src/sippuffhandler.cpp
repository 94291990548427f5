// SPDX-License-Identifier: GPL-3.0-or-later
#include "sippuffhandler.h"

#include "quadrobot/devicekit/healthreport.h"
#include "quadrobot/plugin/log.h"

namespace quadrobot::sippuff {

SipPuffHandler::SipPuffHandler(Params params, std::shared_ptr<IHidBackend> backend, QObject *parent)
    : IControlHandler(parent)
    , m_params(std::move(params))
    , m_backend(std::move(backend))
    , m_reader(m_backend, m_params.match, m_params.backoffInitialMs, m_params.backoffMaximumMs)
    , m_decoder(m_params.layout)
    , m_log(log::get("plugins.sippuff")) {
    m_machine.emplace(m_params.table, m_params.timing);
    m_quietTimer.setSingleShot(true);
    m_quietTimer.setTimerType(Qt::PreciseTimer); // the quiet time is the user's rhythm
    connect(&m_quietTimer, &QTimer::timeout, this, [this] {
        issue(m_machine->advance(monotonicMs()));
        armQuietTimer();
    });
    // Queued: the reader emits from its worker thread, the state machine lives here.
    connect(&m_reader, &HidReader::reportReceived, this, &SipPuffHandler::handleReport,
            Qt::QueuedConnection);
    connect(
        &m_reader, &HidReader::opened, this,
        [this](const QString &device) {
            m_lastCandidates.clear();
            changeHealth(DeviceHealth::Connected,
                         QStringLiteral("Sip/Puff: connected (%1)").arg(device));
        },
        Qt::QueuedConnection);
    connect(
        &m_reader, &HidReader::notFound, this,
        [this](const QString &wanted, const QStringList &candidates, int retryMs) {
            // The list goes to the log once per change, so the therapist can copy the
            // right vendor/product id from it without the log filling up every retry.
            if (candidates != m_lastCandidates) {
                m_lastCandidates = candidates;
                m_log->warn("no HID device matches {}; {} candidate(s):", wanted.toStdString(),
                            candidates.size());
                for (const auto &c : candidates)
                    m_log->warn("  candidate: {}", c.toStdString());
            }
            changeHealth(DeviceHealth::Unavailable,
                         QStringLiteral("Sip/Puff: device %1 not found — plug it in "
                                        "(candidates are listed in the log); retrying in %2 s")
                             .arg(wanted)
                             .arg(retryMs / 1000.0));
        },
        Qt::QueuedConnection);
    connect(
        &m_reader, &HidReader::openFailed, this,
        [this](const QString &device, const QString &error, int retryMs) {
            changeHealth(DeviceHealth::Unavailable,
                         QStringLiteral("Sip/Puff: cannot open %1 (%2); retrying in %3 s")
                             .arg(device, error)
                             .arg(retryMs / 1000.0));
        },
        Qt::QueuedConnection);
    connect(
        &m_reader, &HidReader::lost, this,
        [this](const QString &, int retryMs) {
            // A button held at the moment of unplugging will never report its release.
            m_decoder.reset();
            m_machine.emplace(m_params.table, m_params.timing);
            m_quietTimer.stop();
            changeHealth(DeviceHealth::Lost,
                         QStringLiteral("Sip/Puff: device unplugged — reconnecting in %1 s")
                             .arg(retryMs / 1000.0));
        },
        Qt::QueuedConnection);
}

SipPuffHandler::~SipPuffHandler() {
    stop();
}

void SipPuffHandler::start() {
    m_log->info("looking for {}; commands {}", m_params.match.describe().toStdString(),
                m_params.table.toString().toStdString());
    changeHealth(DeviceHealth::Starting,
                 QStringLiteral("Sip/Puff: looking for %1").arg(m_params.match.describe()));
    m_reader.start();
}

void SipPuffHandler::stop() {
    m_reader.stop();
}

void SipPuffHandler::changeHealth(DeviceHealth health, const QString &message) {
    if (health == this->health() && message == healthMessage())
        return;
    setHealth(health, message);
    devicekit::reportHealth(m_log, QStringLiteral("SipPuff"), instanceId(), health, message);
}

void SipPuffHandler::handleReport(const QByteArray &report, qint64 timeMs) {
    for (const auto &edge : m_decoder.decode(report)) {
        m_log->debug("{} {}", edge.breath == Breath::Sip ? "sip" : "puff",
                     edge.pressed ? "down" : "up");
        issue(edge.pressed ? m_machine->press(edge.breath, timeMs)
                           : m_machine->release(edge.breath, timeMs));
    }
    armQuietTimer();
}

void SipPuffHandler::armQuietTimer() {
    const auto deadline = m_machine->deadline();
    if (!deadline) {
        m_quietTimer.stop();
        return;
    }
    m_quietTimer.start(static_cast<int>(std::max<std::int64_t>(0, *deadline - monotonicMs())));
}

void SipPuffHandler::issue(const std::vector<CommandType> &commands) {
    for (const auto c : commands) {
        m_log->info("{}", commandName(c).toStdString());
        emitCommand(Command{c, {}});
    }
}

} // namespace quadrobot::sippuff
