// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/actions/action.h"

#include <QByteArray>
#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

struct mosquitto;

namespace quadrobot::actions {

/// A publishing MQTT client over libmosquitto (the common bus of home-automation systems:
/// Home Assistant, openHAB, Node-RED, Zigbee2MQTT). A network thread of its own connects,
/// runs mosquitto_loop() and reconnects every 1-4 s whenever the broker is down — also when it
/// was down from the start, which libmosquitto's mosquitto_loop_start() does not retry. The
/// callbacks are handed to the thread that owns this object, so every signal arrives on the
/// GUI thread and nothing here blocks it.
///
/// A publish while the broker is unreachable waits (up to its timeout) for the connection the
/// network thread keeps retrying, then goes out; otherwise it fails with the reason.
class MqttClient : public QObject {
    Q_OBJECT
public:
    explicit MqttClient(ActionSettings::Mqtt settings, QObject *parent = nullptr);
    ~MqttClient() override;

    /// Starts connecting (returns at once). False and *error on bad settings (TLS files).
    bool start(QString *error);
    bool isConnected() const { return m_connected; }
    /// Why the last connection attempt failed ("connection refused", "not authorised"), or "".
    QString lastError() const { return m_lastError; }
    QString brokerName() const;

    /// Publishes; publishDone(id, ok, message) follows once the broker has it (QoS 1/2: its
    /// acknowledgement; QoS 0: written to the socket), or when \a timeoutMs expires.
    void publish(int id, const QString &topic, const QByteArray &payload, int qos, bool retain,
                 int timeoutMs);

signals:
    void publishDone(int id, bool ok, bool timedOut, const QString &message);
    void connectedChanged(bool connected);

private:
    struct Pending {
        QString topic;
        QByteArray payload;
        int qos = 0;
        bool retain = false;
        int mid = -1; ///< libmosquitto message id once handed over
        QElapsedTimer since;
        int timeoutMs = 0;
    };

    void onConnect(int rc);
    void onDisconnect(int rc);
    void onPublish(int mid);
    void send(int id, Pending &p);
    void checkTimeouts();
    void finish(int id, bool ok, bool timedOut, const QString &message);
    /// What the network thread uses; shared so that a thread stuck in a TCP connect at
    /// shutdown outlives this object safely.
    struct Link {
        mosquitto *mosq = nullptr;
        QPointer<MqttClient> owner; ///< set and read as a weak reference only
        QByteArray host;
        int port = 0;
        int keepaliveS = 0;
        std::atomic<bool> stop{false};
        std::atomic<bool> accepted{false}; ///< the broker accepted the last connection
        std::atomic<bool> done{false};
        /// libmosquitto's error log lines of the current connection attempt ("host name
        /// verification failed", OpenSSL's reason): libmosquitto returns only "A TLS error
        /// occurred", the reason is in its log.
        std::mutex errorsMutex;
        QStringList errors;
        /// The reasons collected since the last call, joined for a message; clears them.
        QString takeErrors();
    };
    /// The network thread: connect (blocking, on this thread only), loop, reconnect.
    static void networkLoop(std::shared_ptr<Link> link);

    ActionSettings::Mqtt m_settings;
    mosquitto *m_mosq = nullptr;
    bool m_started = false;
    std::shared_ptr<Link> m_link;
    std::thread m_thread;
    bool m_connected = false;
    QString m_lastError;
    std::map<int, Pending> m_pending; ///< by action run id
    QTimer m_timeouts;
};

} // namespace quadrobot::actions
