// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/threadwakeup.h"

#include <QByteArray>
#include <QObject>
#include <QString>
#include <QUrl>

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

namespace quadrobot::plugins {

/// HTTP POSTs, one at a time and in order, on a thread of its own over libcurl; each answer
/// comes back as finished() on the thread that owns this object (the GUI thread).
///
/// Not QNetworkAccessManager: QtNetwork runs every HTTP request in its own internal thread
/// and hands requests and replies over inside libQt6Network/libQt6Core, which ThreadSanitizer
/// cannot follow (docs/reliability.md "ThreadSanitizer", row 10). Here every hand-over is a
/// std::mutex / std::condition_variable of this class or an eventfd, which it can.
class HttpPoster : public QObject {
    Q_OBJECT
public:
    struct Result {
        int status = 0;        ///< HTTP status; 0 when no HTTP answer came
        QByteArray body;       ///< the response body
        bool timedOut = false; ///< no complete answer within the request's timeout
        QString error;         ///< why there is no answer ("Connection refused"), or ""
    };

    explicit HttpPoster(QObject *parent = nullptr);
    /// Stops the thread; a request in flight is abandoned within about 1 s (libcurl's
    /// progress callback), without a finished() signal.
    ~HttpPoster() override;

    /// Queues a POST of \a body to \a url; \a timeoutMs bounds the whole request (connect,
    /// send, answer). Call from the owner's thread; the first call starts the HTTP thread.
    void post(const QUrl &url, const QByteArray &contentType, const QByteArray &body,
              int timeoutMs);

signals:
    /// One queued POST has an answer or has failed (\a result), in the order of post().
    void finished(const quadrobot::plugins::HttpPoster::Result &result);

private:
    struct Request {
        QByteArray url;
        QByteArray contentType;
        QByteArray body;
        int timeoutMs = 0;
    };
    void run();
    void deliver();
    Result perform(const Request &request);

    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::deque<Request> m_requests; ///< under m_mutex
    std::deque<Result> m_results;   ///< under m_mutex
    bool m_stopping = false;        ///< under m_mutex
    ThreadWakeup m_wakeup{[this] { deliver(); }}; ///< results are waiting (quadrobot/threadwakeup.h)
    std::thread m_thread;
};

} // namespace quadrobot::plugins
