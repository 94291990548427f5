// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/devicekit/backoff.h"
#include "quadrobot/devicekit/streamrecorder.h"
#include "trackerprotocol.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTcpSocket>
#include <QTimer>

namespace quadrobot::eyetribe {

/// The TCP client of the EyeTribe Tracker Server: connects, switches to push mode, keeps
/// the connection alive with heartbeats at the server's heartbeatinterval, follows the
/// 800-802 notifications, notices a dead server by its missing heartbeat replies, and
/// reconnects with back-off. Asynchronous; lives in the UI thread without blocking it.
class TrackerClient : public QObject {
    Q_OBJECT
public:
    struct Params {
        QString host = QStringLiteral("localhost");
        quint16 port = api::kDefaultPort;
        int backoffInitialMs = devicekit::Backoff::kInitialMs;
        int backoffMaximumMs = devicekit::Backoff::kMaximumMs;
    };

    /// Until the server tells its heartbeatinterval: the 250 ms of the API tutorial.
    static constexpr int kDefaultHeartbeatMs = 250;
    /// Heartbeat replies missing for this many intervals mean the server is gone even if
    /// the socket looks open (a hung server, a suspended laptop, a pulled network cable).
    static constexpr int kStaleBeats = 4;
    /// A connect that has not completed in 3 s will not: localhost answers in microseconds.
    static constexpr int kConnectTimeoutMs = 3000;

    explicit TrackerClient(Params params, QObject *parent = nullptr);
    ~TrackerClient() override;

    void start();
    void stop();

    /// True once the server accepted push mode on the current connection.
    bool isReady() const { return m_ready; }
    bool hasEverBeenReady() const { return m_everReady; }
    /// Sends one request line; false when not connected.
    bool send(const QByteArray &request);

    /// Every byte read from the server (and each connect and drop) also goes to
    /// \a recorder; null stops recording. The recorder must outlive the client's use of it.
    void setRecorder(devicekit::StreamRecorder *recorder) { m_recorder = recorder; }
    /// Replay (devicekit::StreamReplayer): a recorded connection opened: start a fresh
    /// message stream, as a new connection does.
    void replayConnected();
    /// Replay: bytes the server sent in the recorded session, handled like live ones.
    void replayBytes(const QByteArray &bytes);

    int heartbeatIntervalMs() const { return m_heartbeatMs; }
    std::optional<bool> isCalibrated() const { return m_calibrated; }
    std::optional<api::TrackerState> trackerState() const { return m_trackerState; }
    QString endpoint() const;

signals:
    void ready();
    void frameReceived(const quadrobot::eyetribe::GazeFrame &frame);
    /// Every reply that is not a frame, heartbeat or tracker get (calibration replies).
    void replyReceived(const quadrobot::eyetribe::TrackerReply &reply);
    /// iscalibrated or trackerstate changed (after a notification or the first get).
    void trackerInfoChanged();
    /// A request failed with a status code other than 200.
    void requestFailed(const QString &category, const QString &request, int statusCode,
                       const QString &message);
    /// The connection is down; the next attempt comes in \a retryMs.
    void disconnected(const QString &reason, int retryMs);

private:
    void connectNow();
    void onConnected();
    void onReadyRead();
    /// Splits \a bytes into messages and handles them; \a live stops at a dropped socket.
    void handleIncoming(const QByteArray &bytes, bool live);
    void onMessage(const TrackerReply &reply);
    void onTrackerValues(const QJsonObject &values);
    void drop(const QString &reason);
    void checkHeartbeat();

    Params m_params;
    QTcpSocket m_socket;
    JsonStreamSplitter m_splitter;
    devicekit::Backoff m_backoff;
    QTimer m_heartbeatTimer;
    QTimer m_reconnectTimer;
    QTimer m_connectTimeout;
    QElapsedTimer m_sinceHeartbeatReply;
    int m_heartbeatMs = kDefaultHeartbeatMs;
    int m_unansweredBeats = 0; ///< heartbeats sent since the server last said anything
    bool m_running = false;
    bool m_ready = false;
    bool m_everReady = false;
    bool m_dropping = false;
    devicekit::StreamRecorder *m_recorder = nullptr;
    std::optional<bool> m_calibrated;
    std::optional<api::TrackerState> m_trackerState;
};

} // namespace quadrobot::eyetribe
