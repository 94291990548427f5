// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/actions/action.h"

#include <QElapsedTimer>
#include <QObject>
#include <QString>

#include <map>
#include <memory>

class QNetworkAccessManager;

namespace quadrobot::actions {

class MqttClient;
class Speaker;

/// The outcome of one action run.
struct ActionResult {
    enum class Status { Ok, Failed, TimedOut };
    int id = 0;
    Action::Type type = Action::Type::Message;
    QString target;      ///< topic, URL, port, program or text, after placeholder expansion
    Status status = Status::Ok;
    QString message;     ///< what happened, in words ("HTTP 503 Service Unavailable")
    qint64 elapsedMs = 0;
    QString item;        ///< the item that ran it
    QString screen;
    SourceLocation where;
    static QString statusName(Status status); ///< "ok", "failed", "timed_out"
};

/// Runs actions without ever blocking the caller (thesis use case 5: a selection changes the
/// environment): every run returns at once with an id and ends with finished(result), which
/// is also written to the session log ("actions") and the event stream (`action_result`).
/// MQTT via libmosquitto, HTTP via QNetworkAccessManager, serial via QSerialPort, programs via
/// QProcess (no shell), speech via espeak-ng, sounds via Qt Multimedia. A failure of one
/// action never stops the others.
class ActionRunner : public QObject {
    Q_OBJECT
public:
    explicit ActionRunner(ActionSettings settings, QObject *parent = nullptr);
    ~ActionRunner() override;

    /// Starts \a action with \a context; returns its run id (> 0).
    int run(const Action &action, const ActionContext &context);
    /// Publishes \a payload on the broker of the settings (the robotic-arm hand-off).
    int publish(const QString &topic, const QByteArray &payload, int qos, const ActionContext &context);
    /// Speaks \a text with the configured voice (Speak key, Yes/No answers, items).
    int speak(const QString &text, const ActionContext &context);

    const ActionSettings &settings() const { return m_settings; }
    MqttClient *mqtt(); ///< created on first use; nullptr without <mqtt host=...>
    int running() const { return static_cast<int>(m_running.size()); }

signals:
    void started(int id, const QString &description);
    void finished(const quadrobot::actions::ActionResult &result);
    /// A message action: text for the caregiver, shown on screen.
    void messageShown(const QString &text);

private:
    struct Run {
        Action action;
        ActionContext context;
        QString target;
        QElapsedTimer since;
    };
    int begin(const Action &action, const ActionContext &context, const QString &target);
    void complete(int id, ActionResult::Status status, const QString &message);
    void runMqtt(int id, const Action &a, const ActionContext &c);
    void runHttp(int id, const Action &a, const ActionContext &c);
    void runSerial(int id, const Action &a, const ActionContext &c);
    void runProgram(int id, const Action &a, const ActionContext &c);
    void runSound(int id, const Action &a);
    Speaker *speaker();

    ActionSettings m_settings;
    std::unique_ptr<MqttClient> m_mqtt;
    std::unique_ptr<Speaker> m_speaker;
    std::unique_ptr<QNetworkAccessManager> m_network;
    std::map<int, Run> m_running;
    int m_nextId = 1;
};

} // namespace quadrobot::actions

Q_DECLARE_METATYPE(quadrobot::actions::ActionResult)
