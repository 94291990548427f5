// SPDX-License-Identifier: GPL-3.0-or-later
// ActionRunner against real endpoints: a local HTTP server (QTcpServer), a pseudo-terminal
// for serial, real programs; every result also in the event stream.
#include "quadrobot/actions/actionrunner.h"
#include "quadrobot/plugin/eventlog.h"

#include "../core/qt_test_env.h"

#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QUrl>
#include <QSignalSpy>
#include <QTcpServer>
#include <QTcpSocket>

#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <optional>

using namespace quadrobot;
using namespace quadrobot::actions;
using testing_env::ensureApp;
using testing_env::waitFor;

namespace {

/// Answers each HTTP request with a fixed status (or never, for timeouts) and keeps it.
class TestHttpServer : public QObject {
public:
    int status = 200;
    bool answer = true;
    QList<QByteArray> requests;

    TestHttpServer() {
        m_server.listen(QHostAddress::LocalHost, 0);
        QObject::connect(&m_server, &QTcpServer::newConnection, this, [this] {
            while (QTcpSocket *s = m_server.nextPendingConnection()) {
                auto buffer = std::make_shared<QByteArray>();
                QObject::connect(s, &QTcpSocket::readyRead, this, [this, s, buffer] {
                    *buffer += s->readAll();
                    const int headerEnd = buffer->indexOf("\r\n\r\n");
                    if (headerEnd < 0)
                        return;
                    int length = 0;
                    for (const QByteArray &line : buffer->left(headerEnd).split('\n')) {
                        if (line.toLower().startsWith("content-length:"))
                            length = line.mid(15).trimmed().toInt();
                    }
                    if (buffer->size() < headerEnd + 4 + length)
                        return;
                    requests.append(*buffer);
                    if (!answer)
                        return;
                    const QByteArray reason = status == 200 ? "OK" : "Service Unavailable";
                    s->write("HTTP/1.1 " + QByteArray::number(status) + " " + reason +
                             "\r\nContent-Length: 2\r\nConnection: close\r\n\r\nok");
                    s->disconnectFromHost();
                });
            }
        });
    }
    int port() const { return m_server.serverPort(); }

private:
    QTcpServer m_server;
};

struct Events {
    QList<QJsonObject> results;
    int id;
    Events() {
        id = EventLog::addObserver([this](const QJsonObject &e) {
            if (e.value("type").toString() == "action_result")
                results.append(e);
        });
    }
    ~Events() { EventLog::removeObserver(id); }
};

std::optional<ActionResult> runAndWait(ActionRunner &runner, const Action &a, int timeoutMs = 5000,
                                       const QString &item = QStringLiteral("Call nurse")) {
    std::optional<ActionResult> result;
    auto c = QObject::connect(&runner, &ActionRunner::finished,
                              [&](const ActionResult &r) { result = r; });
    const int id = runner.run(a, {item, {}, QStringLiteral("main")});
    waitFor([&] { return result.has_value(); }, timeoutMs);
    QObject::disconnect(c);
    if (result) {
        EXPECT_EQ(result->id, id);
    }
    return result;
}

Action http(int port, const QString &method = "POST") {
    Action a;
    a.type = Action::Type::Http;
    a.method = method;
    a.url = QStringLiteral("http://127.0.0.1:%1/alert?who={item}").arg(port);
    a.headers = {{"Content-Type", "application/json"}};
    a.body = QStringLiteral(R"({"alert":"{item}"})");
    a.timeoutMs = 2000;
    return a;
}

} // namespace

TEST(HttpAction, PostsTheExpandedBodyAndReportsOk) {
    ensureApp();
    TestHttpServer server;
    ActionRunner runner({});
    Events events;
    QElapsedTimer t;
    t.start();
    const auto r = runAndWait(runner, http(server.port()));
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, ActionResult::Status::Ok) << r->message.toStdString();
    EXPECT_EQ(r->message, "HTTP 200 OK");
    ASSERT_EQ(server.requests.size(), 1);
    const QByteArray req = server.requests[0];
    EXPECT_TRUE(req.startsWith("POST /alert?who=Call%20nurse HTTP/1.1")) << req.toStdString();
    EXPECT_TRUE(req.contains("Content-Type: application/json"));
    EXPECT_TRUE(req.endsWith(R"({"alert":"Call nurse"})"));
    ASSERT_EQ(events.results.size(), 1);
    EXPECT_EQ(events.results[0].value("status").toString(), "ok");
    EXPECT_EQ(events.results[0].value("action").toString(), "http");
    EXPECT_EQ(events.results[0].value("item").toString(), "Call nurse");
}

// An item name with quotes, a backslash, a line break and Lithuanian letters reaches the
// webhook intact: JSON-escaped in the JSON body, percent-encoded in the URL.
TEST(HttpAction, ItemNamesAreEscapedForTheBodyAndTheUrl) {
    ensureApp();
    TestHttpServer server;
    ActionRunner runner({});
    const QString item = QStringLiteral("Sakyk \"ačiū\" \\ ir\nlabanakt");
    auto r = runAndWait(runner, http(server.port()), 5000, item);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, ActionResult::Status::Ok) << r->message.toStdString();
    ASSERT_EQ(server.requests.size(), 1);
    const QByteArray req = server.requests[0];
    const QByteArray requestLine = req.left(req.indexOf("\r\n"));
    EXPECT_FALSE(requestLine.contains('"')) << requestLine.toStdString();
    const QUrl url(QString::fromLatin1(requestLine.split(' ').value(1)));
    EXPECT_EQ(url.query(QUrl::FullyDecoded), QStringLiteral("who=") + item);
    QJsonParseError error;
    const QByteArray body = req.mid(req.indexOf("\r\n\r\n") + 4);
    const auto doc = QJsonDocument::fromJson(body, &error);
    ASSERT_EQ(error.error, QJsonParseError::NoError) << body.toStdString();
    EXPECT_EQ(doc.object().value("alert").toString(), item);

    // A plain-text body (not JSON) gets the name as it is.
    Action plain = http(server.port());
    plain.headers.clear();
    plain.body = QStringLiteral("Patient chose: {item}");
    r = runAndWait(runner, plain, 5000, item);
    ASSERT_TRUE(r);
    ASSERT_EQ(server.requests.size(), 2);
    EXPECT_TRUE(server.requests[1].endsWith(("Patient chose: " + item).toUtf8()));
}

TEST(HttpAction, ServerErrorIsAFailureWithTheStatus) {
    ensureApp();
    TestHttpServer server;
    server.status = 503;
    ActionRunner runner({});
    const auto r = runAndWait(runner, http(server.port(), "GET"));
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, ActionResult::Status::Failed);
    EXPECT_EQ(r->message, "HTTP 503 Service Unavailable");
}

TEST(HttpAction, SilentServerTimesOutWithoutBlocking) {
    ensureApp();
    TestHttpServer server;
    server.answer = false;
    ActionRunner runner({});
    Action a = http(server.port());
    a.timeoutMs = 300;
    QElapsedTimer t;
    t.start();
    std::optional<ActionResult> result;
    QObject::connect(&runner, &ActionRunner::finished, [&](const ActionResult &r) { result = r; });
    runner.run(a, {});
    EXPECT_LT(t.elapsed(), 50) << "run() must return at once";
    waitFor([&] { return result.has_value(); }, 3000);
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, ActionResult::Status::TimedOut);
    EXPECT_GE(result->elapsedMs, 290);
    EXPECT_LT(result->elapsedMs, 1500);
}

TEST(HttpAction, NobodyListeningFails) {
    ensureApp();
    int port = 0;
    {
        QTcpServer s;
        s.listen(QHostAddress::LocalHost, 0);
        port = s.serverPort();
    }
    ActionRunner runner({});
    const auto r = runAndWait(runner, http(port));
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, ActionResult::Status::Failed);
    EXPECT_TRUE(r->message.contains("refused", Qt::CaseInsensitive)) << r->message.toStdString();
}

namespace {
struct Pty {
    int master = -1;
    QString slave;
    Pty() {
        master = posix_openpt(O_RDWR | O_NOCTTY);
        if (master < 0 || grantpt(master) != 0 || unlockpt(master) != 0)
            return;
        slave = QString::fromLocal8Bit(ptsname(master));
        termios t{};
        tcgetattr(master, &t);
        cfmakeraw(&t);
        tcsetattr(master, TCSANOW, &t);
    }
    ~Pty() {
        if (master >= 0)
            close(master);
    }
    QByteArray read(int expected, int timeoutMs = 3000) {
        QByteArray out;
        QElapsedTimer t;
        t.start();
        while (out.size() < expected && t.elapsed() < timeoutMs) {
            QCoreApplication::processEvents();
            pollfd p{master, POLLIN, 0};
            if (poll(&p, 1, 10) > 0) {
                char buf[256];
                const ssize_t n = ::read(master, buf, sizeof buf);
                if (n > 0)
                    out.append(buf, static_cast<int>(n));
            }
        }
        return out;
    }
};
} // namespace

TEST(SerialAction, WritesExactBytesToTheRelayBoard) {
    ensureApp();
    Pty pty;
    ASSERT_FALSE(pty.slave.isEmpty());
    ActionRunner runner({});
    Action a;
    a.type = Action::Type::Serial;
    a.port = pty.slave;
    a.baud = 9600;
    a.bytes = QByteArray::fromHex("A00101A2"); // LCUS-1 USB relay: channel 1 on
    std::optional<ActionResult> result;
    QObject::connect(&runner, &ActionRunner::finished, [&](const ActionResult &r) { result = r; });
    runner.run(a, {});
    EXPECT_EQ(pty.read(4), QByteArray::fromHex("A00101A2"));
    waitFor([&] { return result.has_value(); });
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, ActionResult::Status::Ok) << result->message.toStdString();
}

TEST(SerialAction, TextWithPlaceholderAndMissingPort) {
    ensureApp();
    Pty pty;
    ActionRunner runner({});
    Action a;
    a.type = Action::Type::Serial;
    a.port = pty.slave;
    a.text = QStringLiteral("GO {item}\r\n");
    std::optional<ActionResult> result;
    QObject::connect(&runner, &ActionRunner::finished, [&](const ActionResult &r) { result = r; });
    runner.run(a, {QStringLiteral("forward"), {}, {}});
    EXPECT_EQ(pty.read(12), QByteArray("GO forward\r\n"));
    waitFor([&] { return result.has_value(); });
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, ActionResult::Status::Ok);

    a.port = QStringLiteral("/dev/does-not-exist-quadrobot");
    const auto r = runAndWait(runner, a);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, ActionResult::Status::Failed);
    EXPECT_TRUE(r->message.startsWith("cannot open /dev/does-not-exist-quadrobot")) << r->message.toStdString();
}

TEST(ProgramAction, RunsWithoutAShellAndReportsExitCodes) {
    ensureApp();
    ActionRunner runner({});
    Action a;
    a.type = Action::Type::Program;
    a.program = QStringLiteral("/bin/echo");
    a.arguments = {QStringLiteral("patient chose"), QStringLiteral("{item}; rm -rf /")};
    auto r = runAndWait(runner, a);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, ActionResult::Status::Ok);
    // Arguments are passed as they are: no shell splits or runs the "; rm" part.
    EXPECT_EQ(r->message, "patient chose Call nurse; rm -rf /");

    a.program = QStringLiteral("/bin/false");
    a.arguments.clear();
    r = runAndWait(runner, a);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, ActionResult::Status::Failed);
    EXPECT_EQ(r->message, "exit code 1");

    a.program = QStringLiteral("/nonexistent/quadrobot-relay");
    r = runAndWait(runner, a);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, ActionResult::Status::Failed);
    EXPECT_TRUE(r->message.startsWith("cannot start /nonexistent/quadrobot-relay"));

    a.program = QStringLiteral("/bin/sleep");
    a.arguments = {QStringLiteral("5")};
    a.timeoutMs = 300;
    r = runAndWait(runner, a);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, ActionResult::Status::TimedOut);
}

TEST(ProgramAction, ArgumentsGetTheItemNameLiterally) {
    ensureApp();
    ActionRunner runner({});
    Action a;
    a.type = Action::Type::Program;
    a.program = QStringLiteral("/usr/bin/printf");
    a.arguments = {QStringLiteral("[%s]"), QStringLiteral("{item}")};
    const QString item = QStringLiteral("\"Gerti\" \\ $(id) ąžuolas\nantra eilutė");
    const auto r = runAndWait(runner, a, 5000, item);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, ActionResult::Status::Ok) << r->message.toStdString();
    EXPECT_EQ(r->message, "[" + item + "]");
}

TEST(MessageAction, IsShownAndOk) {
    ensureApp();
    ActionRunner runner({});
    QSignalSpy shown(&runner, &ActionRunner::messageShown);
    Action a;
    a.type = Action::Type::Message;
    a.text = QStringLiteral("{item}: please come to the bed");
    const auto r = runAndWait(runner, a);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, ActionResult::Status::Ok);
    ASSERT_EQ(shown.size(), 1);
    EXPECT_EQ(shown[0][0].toString(), "Call nurse: please come to the bed");
}

TEST(MqttAction, WithoutBrokerConfiguredFailsClearly) {
    ensureApp();
    ActionRunner runner({});
    Action a;
    a.type = Action::Type::Mqtt;
    a.topic = QStringLiteral("home/light");
    const auto r = runAndWait(runner, a);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, ActionResult::Status::Failed);
    EXPECT_TRUE(r->message.startsWith("no MQTT broker configured"));
}
