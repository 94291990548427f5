// SPDX-License-Identifier: GPL-3.0-or-later
// quadrobot-actions-bench [--count N]: latency of item actions (docs/actions.md).
//  - MQTT: a mosquitto broker started on a free loopback port, a libmosquitto subscriber;
//    run() -> message at the subscriber, run() -> action result, per QoS;
//  - HTTP: a local QTcpServer answering 200; run() -> result;
//  - the time run() itself takes on the GUI thread (it must never block);
//  - speech: espeak-ng synthesis time against the length of the speech (real-time factor).
#include "quadrobot/actions/actionrunner.h"
#include "quadrobot/actions/mqttclient.h"
#include "quadrobot/actions/speaker.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QThread>

#include <mosquitto.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <cstdio>
#include <mutex>
#include <optional>
#include <vector>

using namespace quadrobot::actions;
using Clock = std::chrono::steady_clock;

namespace {

struct Stats {
    double median = 0, p99 = 0, max = 0;
};

Stats stats(std::vector<double> v) {
    Stats s;
    if (v.empty())
        return s;
    std::sort(v.begin(), v.end());
    s.median = v[v.size() / 2];
    s.p99 = v[std::min(v.size() - 1, static_cast<size_t>(static_cast<double>(v.size()) * 0.99))];
    s.max = v.back();
    return s;
}

void row(const char *what, const Stats &s, size_t n) {
    std::printf("| %-44s | %8.3f | %8.3f | %8.3f | %5zu |\n", what, s.median, s.p99, s.max, n);
}

double ms(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

bool waitUntil(const std::function<bool()> &done, int timeoutMs) {
    QElapsedTimer t;
    t.start();
    while (!done() && t.elapsed() < timeoutMs)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
    return done();
}

struct Received {
    std::mutex mutex;
    std::vector<Clock::time_point> at;
};

} // namespace

int main(int argc, char *argv[]) {
    QCoreApplication app(argc, argv);
    QCommandLineParser parser;
    parser.addHelpOption();
    const QCommandLineOption countOpt("count", "Runs per measurement.", "N", "300");
    parser.addOption(countOpt);
    parser.process(app);
    const int count = parser.value(countOpt).toInt();

    std::printf("| measurement (ms)                             |   median |      p99 |      max |     n |\n");
    std::printf("|---|---:|---:|---:|---:|\n");
    std::vector<double> runCall;

    // MQTT through a real broker.
    QTemporaryDir dir;
    int port = 0;
    {
        QTcpServer s;
        s.listen(QHostAddress::LocalHost, 0);
        port = s.serverPort();
    }
    QFile conf(dir.filePath("mosquitto.conf"));
    conf.open(QIODevice::WriteOnly);
    conf.write(QStringLiteral("listener %1 127.0.0.1\nallow_anonymous true\n").arg(port).toUtf8());
    conf.close();
    QProcess broker;
    broker.start(QStringLiteral("/usr/sbin/mosquitto"), {QStringLiteral("-c"), conf.fileName()});
    if (broker.waitForStarted(3000)) {
        waitUntil([&] {
            QTcpSocket t;
            t.connectToHost(QHostAddress::LocalHost, static_cast<quint16>(port));
            return t.waitForConnected(50);
        }, 5000);
        Received received;
        mosquitto_lib_init();
        mosquitto *sub = mosquitto_new(nullptr, true, &received);
        std::atomic<bool> subscribed{false};
        mosquitto_connect_callback_set(sub, [](mosquitto *m, void *, int) {
            mosquitto_subscribe(m, nullptr, "bench/#", 1);
        });
        mosquitto_subscribe_callback_set(sub, [](mosquitto *, void *, int, int, const int *) {});
        mosquitto_message_callback_set(sub, [](mosquitto *, void *obj, const mosquitto_message *) {
            auto *r = static_cast<Received *>(obj);
            std::lock_guard lock(r->mutex);
            r->at.push_back(Clock::now());
        });
        mosquitto_connect(sub, "127.0.0.1", port, 30);
        mosquitto_loop_start(sub);
        QThread::msleep(300);
        (void)subscribed;

        ActionSettings settings;
        settings.mqtt.host = QStringLiteral("127.0.0.1");
        settings.mqtt.port = port;
        ActionRunner runner(settings);
        runner.mqtt();
        waitUntil([&] { return runner.mqtt()->isConnected(); }, 5000);
        for (int qos : {0, 1}) {
            std::vector<double> toSubscriber, toResult;
            for (int i = 0; i < count; ++i) {
                std::optional<Clock::time_point> done;
                auto c = QObject::connect(&runner, &ActionRunner::finished,
                                          [&](const ActionResult &) { done = Clock::now(); });
                size_t before;
                {
                    std::lock_guard lock(received.mutex);
                    before = received.at.size();
                }
                Action a;
                a.type = Action::Type::Mqtt;
                a.topic = QStringLiteral("bench/light");
                a.payload = QStringLiteral("ON");
                a.qos = qos;
                const auto start = Clock::now();
                runner.run(a, {QStringLiteral("Light"), {}, QStringLiteral("bench")});
                runCall.push_back(ms(start, Clock::now()));
                waitUntil([&] {
                    std::lock_guard lock(received.mutex);
                    return done.has_value() && received.at.size() > before;
                }, 5000);
                QObject::disconnect(c);
                std::lock_guard lock(received.mutex);
                if (done && received.at.size() > before) {
                    toResult.push_back(ms(start, *done));
                    toSubscriber.push_back(ms(start, received.at[before]));
                }
            }
            row(qos == 0 ? "MQTT QoS 0: selection -> subscriber has it" :
                           "MQTT QoS 1: selection -> subscriber has it", stats(toSubscriber), toSubscriber.size());
            row(qos == 0 ? "MQTT QoS 0: selection -> result (written)" :
                           "MQTT QoS 1: selection -> result (PUBACK)", stats(toResult), toResult.size());
        }
        mosquitto_disconnect(sub);
        mosquitto_loop_stop(sub, true);
        mosquitto_destroy(sub);
        broker.terminate();
        broker.waitForFinished(3000);
    } else {
        std::printf("| MQTT: /usr/sbin/mosquitto not installed, skipped | | | | |\n");
    }

    // HTTP webhook on loopback.
    {
        QTcpServer server;
        server.listen(QHostAddress::LocalHost, 0);
        QObject::connect(&server, &QTcpServer::newConnection, [&] {
            QTcpSocket *s = server.nextPendingConnection();
            QObject::connect(s, &QTcpSocket::readyRead, [s] {
                s->readAll();
                s->write("HTTP/1.1 200 OK\r\nContent-Length: 0\r\nConnection: close\r\n\r\n");
                s->disconnectFromHost();
            });
        });
        ActionRunner runner({});
        std::vector<double> toResult;
        for (int i = 0; i < count; ++i) {
            std::optional<Clock::time_point> done;
            auto c = QObject::connect(&runner, &ActionRunner::finished,
                                      [&](const ActionResult &) { done = Clock::now(); });
            Action a;
            a.type = Action::Type::Http;
            a.method = QStringLiteral("POST");
            a.url = QStringLiteral("http://127.0.0.1:%1/alert").arg(server.serverPort());
            a.body = QStringLiteral("{item}");
            const auto start = Clock::now();
            runner.run(a, {QStringLiteral("Call nurse"), {}, {}});
            runCall.push_back(ms(start, Clock::now()));
            waitUntil([&] { return done.has_value(); }, 5000);
            QObject::disconnect(c);
            if (done)
                toResult.push_back(ms(start, *done));
        }
        row("HTTP POST webhook: selection -> 200 result", stats(toResult), toResult.size());
    }
    row("run() on the GUI thread (must not block)", stats(runCall), runCall.size());

    // Speech synthesis.
    std::printf("\n| speech (espeak-ng) | voice | audio s | synthesis ms | real-time factor |\n");
    std::printf("|---|---|---:|---:|---:|\n");
    const std::vector<std::pair<QString, QString>> sentences{
        {"en", "Yes"},
        {"en", "I am thirsty, please bring me some water."},
        {"en", "Please call the nurse, my back hurts and I would like to turn over."},
        {"lt", "Man skauda galvą. Prašau atnešti vandens."}};
    for (const auto &[lang, text] : sentences) {
        ActionSettings::Speech s;
        s.language = lang;
        QString error;
        SpeechSynthesizer::render(text, s, &error); // warm-up (voice loading)
        std::vector<double> times;
        double duration = 0;
        for (int i = 0; i < 5; ++i) {
            const auto start = Clock::now();
            const auto pcm = SpeechSynthesizer::render(text, s, &error);
            times.push_back(ms(start, Clock::now()));
            duration = pcm ? pcm->durationS() : 0;
        }
        const double med = stats(times).median;
        std::printf("| \"%s\" | %s | %.2f | %.1f | %.3f |\n", qPrintable(text), qPrintable(lang),
                    duration, med, duration > 0 ? med / 1000.0 / duration : 0.0);
    }
    return 0;
}
