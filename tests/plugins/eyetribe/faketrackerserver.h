// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QList>
#include <QPointer>
#include <QTcpServer>
#include <QTcpSocket>

#include <vector>

namespace quadrobot::testing {

/// An EyeTribe Tracker Server stand-in on a loopback port, answering the documented
/// requests (EyeTribe documentation "API Reference") the way the real server does. Its
/// behaviour is switchable so tests can play a refusing, hung or vanishing server.
class FakeTrackerServer : public QObject {
    Q_OBJECT
public:
    int heartbeatIntervalMs = 100;
    bool answerHeartbeats = true;
    int setStatusCode = 200;
    bool isCalibrated = true;
    int trackerState = 0;
    int calibrationStartStatus = 200;
    double calibrationDegrees = 0.62;

    /// Every request received, in order, from any client.
    std::vector<QJsonObject> requests;
    int heartbeats = 0;

    bool listen(quint16 port = 0) {
        if (!m_server.isListening() && !m_server.listen(QHostAddress::LocalHost, port))
            return false;
        m_port = m_server.serverPort();
        return true;
    }
    quint16 port() const { return m_port; }
    int clientCount() const {
        int n = 0;
        for (const auto &c : m_clients)
            n += c && c->state() == QAbstractSocket::ConnectedState;
        return n;
    }

    FakeTrackerServer() {
        connect(&m_server, &QTcpServer::newConnection, this, [this] {
            while (QTcpSocket *s = m_server.nextPendingConnection()) {
                // Frames are pushed as they are computed; Nagle + delayed ACK would hold
                // them ~40 ms and measure the kernel, not the client.
                s->setSocketOption(QAbstractSocket::LowDelayOption, 1);
                m_clients.append(s);
                connect(s, &QTcpSocket::readyRead, this, [this, s] { onRead(s); });
            }
        });
    }

    /// Pushes one message line to every connected client.
    void broadcast(const QJsonObject &message) {
        const QByteArray line = QJsonDocument(message).toJson(QJsonDocument::Compact) + '\n';
        for (const auto &c : m_clients)
            if (c)
                c->write(line);
    }
    void broadcastRaw(const QByteArray &bytes) {
        for (const auto &c : m_clients)
            if (c)
                c->write(bytes);
    }

    /// A pushed frame as the server sends it in push mode.
    static QJsonObject frameMessage(const QJsonObject &frame) {
        return {{"category", "tracker"},
                {"request", "get"},
                {"statuscode", 200},
                {"values", QJsonObject{{"frame", frame}}}};
    }
    static QJsonObject frame(qint64 timeMs, int state, double x, double y) {
        const QJsonObject p{{"x", x}, {"y", y}};
        const QJsonObject eye{{"avg", p},
                              {"raw", p},
                              {"psize", 17.5},
                              {"pcenter", QJsonObject{{"x", 0.5}, {"y", 0.5}}}};
        return {{"avg", p},
                {"raw", p},
                {"fix", false},
                {"state", state},
                {"time", double(timeMs)},
                {"timestamp", "2019-12-18 11:28:46.000"},
                {"lefteye", eye},
                {"righteye", eye}};
    }
    void sendFrame(qint64 timeMs, int state, double x, double y) {
        broadcast(frameMessage(frame(timeMs, state, x, y)));
    }
    void notify(int code) { broadcast({{"category", "tracker"}, {"statuscode", code}}); }

    /// Closes every client connection (the server process died or restarted).
    void dropClients() {
        for (const auto &c : m_clients)
            if (c)
                c->abort();
        m_clients.clear();
    }
    void close() {
        dropClients();
        m_server.close();
    }

private:
    void onRead(QTcpSocket *s) {
        m_buffers[s] += s->readAll();
        QByteArray &buf = m_buffers[s];
        qsizetype nl;
        while ((nl = buf.indexOf('\n')) >= 0) {
            const QByteArray line = buf.left(nl);
            buf.remove(0, nl + 1);
            const QJsonObject req = QJsonDocument::fromJson(line).object();
            requests.push_back(req);
            answer(s, req);
        }
    }

    void reply(QTcpSocket *s, const QJsonObject &o) {
        s->write(QJsonDocument(o).toJson(QJsonDocument::Compact) + '\n');
    }

    void answer(QTcpSocket *s, const QJsonObject &req) {
        const QString category = req.value("category").toString();
        const QString request = req.value("request").toString();
        if (category == "heartbeat") {
            ++heartbeats;
            if (answerHeartbeats)
                reply(s, {{"category", "heartbeat"}, {"statuscode", 200}});
            return;
        }
        if (category == "tracker" && request == "set") {
            if (setStatusCode == 200)
                reply(s, {{"category", "tracker"}, {"request", "set"}, {"statuscode", 200}});
            else
                reply(s,
                      {{"category", "tracker"},
                       {"request", "set"},
                       {"statuscode", setStatusCode},
                       {"values", QJsonObject{{"statusmessage", "set failed, internal error"}}}});
            return;
        }
        if (category == "tracker" && request == "get") {
            QJsonObject values;
            for (const auto &v : req.value("values").toArray()) {
                const QString k = v.toString();
                if (k == "heartbeatinterval")
                    values[k] = heartbeatIntervalMs;
                else if (k == "iscalibrated")
                    values[k] = isCalibrated;
                else if (k == "iscalibrating")
                    values[k] = false;
                else if (k == "trackerstate")
                    values[k] = trackerState;
                else if (k == "push")
                    values[k] = true;
                else if (k == "version")
                    values[k] = 1;
                else if (k == "framerate")
                    values[k] = 30;
                else if (k == "screenresw")
                    values[k] = 1920;
                else if (k == "screenresh")
                    values[k] = 1080;
            }
            reply(s, {{"category", "tracker"},
                      {"request", "get"},
                      {"statuscode", 200},
                      {"values", values}});
            return;
        }
        if (category == "calibration") {
            if (request == "start") {
                m_calibPoints = req.value("values").toObject().value("pointcount").toInt();
                m_calibDone = 0;
                m_calibTargets = QJsonArray();
                if (calibrationStartStatus != 200) {
                    reply(s,
                          {{"category", "calibration"},
                           {"request", "start"},
                           {"statuscode", calibrationStartStatus},
                           {"values", QJsonObject{{"statusmessage", "calibration not possible"}}}});
                    return;
                }
            } else if (request == "pointstart") {
                m_calibTargets.append(req.value("values").toObject());
            } else if (request == "pointend") {
                if (++m_calibDone == m_calibPoints) {
                    QJsonArray points;
                    for (const auto &t : m_calibTargets) {
                        const QJsonObject xy = t.toObject();
                        points.append(QJsonObject{
                            {"state", 2},
                            {"cp", xy},
                            {"mecp", QJsonObject{{"x", xy["x"].toDouble() + 3},
                                                 {"y", xy["y"].toDouble() - 2}}},
                            {"acd",
                             QJsonObject{{"ad", calibrationDegrees}, {"adl", 0.6}, {"adr", 0.7}}},
                            {"mepix", QJsonObject{{"mep", 21.0}, {"mepl", 20.0}, {"mepr", 22.0}}},
                            {"asdp", QJsonObject{{"asd", 9.0}, {"asdl", 8.0}, {"asdr", 10.0}}}});
                    }
                    isCalibrated = true;
                    reply(s, {{"category", "calibration"},
                              {"request", "pointend"},
                              {"statuscode", 200},
                              {"values", QJsonObject{{"calibresult",
                                                      QJsonObject{{"result", true},
                                                                  {"deg", calibrationDegrees},
                                                                  {"degl", 0.6},
                                                                  {"degr", 0.7},
                                                                  {"calibpoints", points}}}}}});
                    return;
                }
            }
            reply(s, {{"category", "calibration"}, {"request", request}, {"statuscode", 200}});
        }
    }

    QTcpServer m_server;
    quint16 m_port = 0;
    QList<QPointer<QTcpSocket>> m_clients;
    QHash<QTcpSocket *, QByteArray> m_buffers;
    int m_calibPoints = 0;
    int m_calibDone = 0;
    QJsonArray m_calibTargets;
};

} // namespace quadrobot::testing
