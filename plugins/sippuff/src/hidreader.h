// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "hidtransport.h"
#include "quadrobot/devicekit/backoff.h"
#include "quadrobot/threadwakeup.h"

#include <QByteArray>
#include <QObject>
#include <QStringList>
#include <QThread>

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>

namespace quadrobot::sippuff {

/// Monotonic milliseconds shared by the reader thread and the handler.
std::int64_t monotonicMs();

/// Finds, opens and reads the HID device on a worker thread, so a blocking hid_read never
/// stalls the UI. Reopens with back-off when the device goes away. The worker hands what it
/// saw to the thread this object lives in (the UI thread) through a queue under m_mutex, and
/// the signals are emitted there, in order: no Qt value is shared between the two threads
/// (docs/reliability.md "ThreadSanitizer").
class HidReader : public QObject {
    Q_OBJECT
public:
    HidReader(std::shared_ptr<IHidBackend> backend, HidDeviceMatch match,
              int backoffInitialMs = devicekit::Backoff::kInitialMs,
              int backoffMaximumMs = devicekit::Backoff::kMaximumMs);
    ~HidReader() override;

    void start();
    /// Stops the worker and waits for it (at most one read timeout).
    void stop();

    /// A read returns at once when a report arrives; the timeout only bounds how long
    /// stop() waits for the worker, so 100 ms costs no latency.
    static constexpr int kReadTimeoutMs = 100;

signals:
    void reportReceived(const QByteArray &report, qint64 timeMs);
    void opened(const QString &description);
    /// No enumerated device matched; \a candidates describes every HID interface seen.
    void notFound(const QString &wanted, const QStringList &candidates, int retryMs);
    void openFailed(const QString &device, const QString &error, int retryMs);
    void lost(const QString &device, int retryMs);

private:
    /// What the worker saw, waiting for deliver(); every string and byte array in it is the
    /// worker's only reference, given up when queued.
    struct Event {
        enum class Kind { Report, Opened, NotFound, OpenFailed, Lost } kind;
        QByteArray report;
        qint64 timeMs = 0;
        QString device; ///< the device, or the wanted device for NotFound
        QString error;
        QStringList candidates;
        int retryMs = 0;
    };

    void run();
    /// Worker thread: queues \a event and wakes deliver() if the queue was empty.
    void post(Event event);
    /// This object's thread: emits the queued events' signals, oldest first.
    void deliver();
    /// Sleeps \a ms unless stop() is called; returns false when stopping.
    bool pause(int ms);

    std::shared_ptr<IHidBackend> m_backend;
    HidDeviceMatch m_match;
    devicekit::Backoff m_backoff;
    /// The worker queued events: deliver() runs in this object's thread. An eventfd, not a
    /// queued signal, so that the reader thread never posts into this thread's Qt event list
    /// (docs/reliability.md "ThreadSanitizer", row 15). Outlives m_thread.
    ThreadWakeup m_wakeup{[this] { deliver(); }};
    std::unique_ptr<QThread> m_thread;
    std::mutex m_mutex;
    std::condition_variable m_wake;
    bool m_stopping = false;
    std::deque<Event> m_events; ///< under m_mutex
};

} // namespace quadrobot::sippuff
