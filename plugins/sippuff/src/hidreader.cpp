// SPDX-License-Identifier: GPL-3.0-or-later
#include "hidreader.h"

#include "quadrobot/tsan.h"

#include <QStringList>

#include <chrono>

namespace quadrobot::sippuff {

namespace {

/// A copy that shares no data with \a s: Qt's reference count of implicitly shared data is
/// partly updated inside libQt6Core, where TSan cannot see it, so the worker gives the UI
/// thread strings it no longer holds any part of.
QString detached(const QString &s) {
    return QString(s.constData(), s.size());
}

} // namespace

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
    // The release pairs with the acquire in stop(): QThread::wait() returning comes after
    // everything run() did, through a futex TSan cannot see (quadrobot/tsan.h).
    m_thread.reset(QThread::create([this] {
        run();
        tsan::release(this);
    }));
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
    tsan::acquire(this);
    m_thread.reset();
}

void HidReader::post(Event event) {
    bool wake = false;
    {
        std::lock_guard lock(m_mutex);
        wake = m_events.empty();
        m_events.push_back(std::move(event));
    }
    // One wake-up per batch: deliver() takes everything queued until it runs.
    if (wake)
        m_wakeup.wake();
}

void HidReader::deliver() {
    std::deque<Event> events;
    {
        std::lock_guard lock(m_mutex);
        events.swap(m_events);
    }
    for (const Event &e : events) {
        switch (e.kind) {
        case Event::Kind::Report:
            emit reportReceived(e.report, e.timeMs);
            break;
        case Event::Kind::Opened:
            emit opened(e.device);
            break;
        case Event::Kind::NotFound:
            emit notFound(e.device, e.candidates, e.retryMs);
            break;
        case Event::Kind::OpenFailed:
            emit openFailed(e.device, e.error, e.retryMs);
            break;
        case Event::Kind::Lost:
            emit lost(e.device, e.retryMs);
            break;
        }
    }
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
            Event e{Event::Kind::NotFound, {}, 0, {}, {}, {}, 0};
            for (const auto &d : devices)
                e.candidates << detached(d.describe());
            e.device = detached(m_match.describe());
            e.retryMs = m_backoff.nextDelayMs();
            const int delay = e.retryMs;
            post(std::move(e));
            if (!pause(delay))
                return;
            continue;
        }
        QString error;
        auto connection = m_backend->open(*found, &error);
        if (!connection) {
            const int delay = m_backoff.nextDelayMs();
            post({Event::Kind::OpenFailed, {}, 0, detached(found->describe()), detached(error),
                  {}, delay});
            if (!pause(delay))
                return;
            continue;
        }
        const QString description = found->describe();
        post({Event::Kind::Opened, {}, 0, detached(description), {}, {}, 0});
        m_backoff.reset();
        QByteArray report;
        while (!stopping()) {
            const int r = connection->read(&report, kReadTimeoutMs);
            if (r < 0) {
                connection.reset();
                // A replug re-enumerates within ~1 s; the first retry comes quickly.
                const int delay = m_backoff.nextDelayMs();
                post({Event::Kind::Lost, {}, 0, detached(description), {}, {}, delay});
                if (!pause(delay))
                    return;
                break;
            }
            if (r > 0) // a copy of the bytes: the buffer stays the worker's
                post({Event::Kind::Report, QByteArray(report.constData(), report.size()),
                      monotonicMs(), {}, {}, {}, 0});
        }
    }
}

} // namespace quadrobot::sippuff
