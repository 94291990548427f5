// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "hidtransport.h"
#include "quadrobot/devicekit/backoff.h"

#include <QByteArray>
#include <QObject>
#include <QThread>

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>

namespace quadrobot::sippuff {

/// Monotonic milliseconds shared by the reader thread and the handler.
std::int64_t monotonicMs();

/// Finds, opens and reads the HID device on a worker thread, so a blocking hid_read never
/// stalls the UI. Reopens with back-off when the device goes away. Signals are emitted
/// from the worker thread; connect them to objects in the UI thread (queued delivery).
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
    void run();
    /// Sleeps \a ms unless stop() is called; returns false when stopping.
    bool pause(int ms);

    std::shared_ptr<IHidBackend> m_backend;
    HidDeviceMatch m_match;
    devicekit::Backoff m_backoff;
    std::unique_ptr<QThread> m_thread;
    std::mutex m_mutex;
    std::condition_variable m_wake;
    bool m_stopping = false;
};

} // namespace quadrobot::sippuff
