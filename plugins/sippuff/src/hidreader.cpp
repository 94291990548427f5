// SPDX-License-Identifier: GPL-3.0-or-later
#include "hidreader.h"

#include <QStringList>

#include <chrono>

namespace quadrobot::sippuff {

std::int64_t monotonicMs() {
    using namespace std::chrono;
    return duration_cast<milliseconds>(steady_clock::now().time_since_epoch()).count();
}

HidReader::HidReader(std::shared_ptr<IHidBackend> backend, HidDeviceMatch match,
                     int backoffInitialMs, int backoffMaximumMs)
    : m_backend(std::move(backend))
    , m_match(std::move(match))
    , m_backoff(backoffInitialMs, backoffMaximumMs) {}

HidReader::~HidReader() {
    stop();
}

void HidReader::start() {
    if (m_thread)
        return;
    {
        std::lock_guard lock(m_mutex);
        m_stopping = false;
    }
    m_thread.reset(QThread::create([this] { run(); }));
    m_thread->setObjectName(QStringLiteral("sippuff-hid"));
    m_thread->start();
}

void HidReader::stop() {
    if (!m_thread)
        return;
    {
        std::lock_guard lock(m_mutex);
        m_stopping = true;
    }
    m_wake.notify_all();
    m_thread->wait();
    m_thread.reset();
}

bool HidReader::pause(int ms) {
    std::unique_lock lock(m_mutex);
    m_wake.wait_for(lock, std::chrono::milliseconds(ms), [this] { return m_stopping; });
    return !m_stopping;
}

void HidReader::run() {
    const auto stopping = [this] {
        std::lock_guard lock(m_mutex);
        return m_stopping;
    };
    while (!stopping()) {
        const auto devices = m_backend->enumerate();
        const HidDeviceInfo *found = nullptr;
        for (const auto &d : devices) {
            if (m_match.matches(d)) {
                found = &d;
                break;
            }
        }
        if (!found) {
            QStringList candidates;
            for (const auto &d : devices)
                candidates << d.describe();
            const int delay = m_backoff.nextDelayMs();
            emit notFound(m_match.describe(), candidates, delay);
            if (!pause(delay))
                return;
            continue;
        }
        QString error;
        auto connection = m_backend->open(*found, &error);
        if (!connection) {
            const int delay = m_backoff.nextDelayMs();
            emit openFailed(found->describe(), error, delay);
            if (!pause(delay))
                return;
            continue;
        }
        const QString description = found->describe();
        emit opened(description);
        m_backoff.reset();
        QByteArray report;
        while (!stopping()) {
            const int r = connection->read(&report, kReadTimeoutMs);
            if (r < 0) {
                connection.reset();
                // A replug re-enumerates within ~1 s; the first retry comes quickly.
                const int delay = m_backoff.nextDelayMs();
                emit lost(description, delay);
                if (!pause(delay))
                    return;
                break;
            }
            if (r > 0)
                emit reportReceived(report, monotonicMs());
        }
    }
}

} // namespace quadrobot::sippuff
