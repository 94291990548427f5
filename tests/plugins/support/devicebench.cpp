// SPDX-License-Identifier: GPL-3.0-or-later
// Device benchmark (issue 5): latency from a device event arriving (HID report returned by
// the transport, ThinkGear packet written to the serial line, EyeTribe frame written by the
// server) to the fused command leaving NaiveFuser towards the screen, and parser
// throughput. Prints a table. Run: build/dev/bin/quadrobot_device_bench [repetitions]
#include "eyetribehandler.h"
#include "fakehid.h"
#include "faketrackerserver.h"
#include "mindwavehandler.h"
#include "ptypair.h"
#include "qtapp.h"
#include "sippuffhandler.h"
#include "thinkgearparser.h"
#include "trackerprotocol.h"

#include "quadrobot/plugin/factory.h"
#include "quadrobot/plugin/log.h"

#include <QFile>
#include <QPluginLoader>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

using namespace quadrobot;
using Clock = std::chrono::steady_clock;

namespace {

struct Stats {
    double median = 0, p99 = 0, max = 0;
    std::size_t n = 0;
};

Stats summarize(std::vector<double> v) {
    Stats s;
    s.n = v.size();
    if (v.empty())
        return s;
    std::sort(v.begin(), v.end());
    s.median = v[v.size() / 2];
    s.p99 = v[std::min(v.size() - 1, std::size_t(double(v.size()) * 0.99))];
    s.max = v.back();
    return s;
}

double msSince(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

IFuser *loadNaiveFuser() {
    static QPluginLoader loader(QStringLiteral(QUADROBOT_PLUGIN_DIR "/naivefuser.so"));
    auto *factory = qobject_cast<IFuserFactory *>(loader.instance());
    if (!factory) {
        std::fprintf(stderr, "cannot load NaiveFuser: %s\n", qPrintable(loader.errorString()));
        return nullptr;
    }
    QString error;
    return factory->createFuser({}, &error);
}

/// ThinkGear eSense packet bytes (independent framing, as in the tests).
QByteArray eSense(int poor, int attention, int meditation) {
    QByteArray p;
    p.append(char(0x02)).append(char(poor)).append(char(0x04)).append(char(attention));
    p.append(char(0x05)).append(char(meditation));
    unsigned sum = 0;
    for (char c : p)
        sum += static_cast<unsigned char>(c);
    return QByteArray("\xAA\xAA", 2) + char(p.size()) + p + char(~sum & 0xFF);
}

Stats mindwaveLatency(int reps) {
    testing::PtyPair pty;
    mindwave::MindWaveHandler::Params p;
    p.port = pty.slavePath();
    p.commands.refractoryMs = 0;
    mindwave::MindWaveHandler handler(p);
    std::unique_ptr<IFuser> fuser(loadNaiveFuser());
    fuser->addHandler(&handler);
    int selects = 0;
    QObject::connect(fuser.get(), &IFuser::selectCurrent, [&] { ++selects; });
    handler.start();
    pty.write(eSense(0, 20, 20));
    testing::waitUntil([&] { return handler.health() == DeviceHealth::Connected; });
    std::vector<double> lat;
    for (int i = 0; i < reps; ++i) {
        const int before = selects;
        const auto t0 = Clock::now();
        pty.write(eSense(0, 90, 20));
        testing::waitUntil([&] { return selects > before; }, 2000);
        lat.push_back(msSince(t0));
        pty.write(eSense(0, 20, 20)); // re-arm (hysteresis)
        testing::spin(2);
    }
    return summarize(lat);
}

Stats sipPuffLatency(int reps, bool sip, int quietMs) {
    auto shared = std::make_shared<testing::FakeHidBackend::Shared>();
    shared->devices = {testing::FakeHidBackend::breeze()};
    sippuff::SipPuffHandler::Params p;
    p.match.vendorId = 0x1234;
    p.match.productId = 0x0b12;
    p.timing.quietMs = quietMs;
    p.timing.debounceMs = 0;
    sippuff::SipPuffHandler handler(p, std::make_shared<testing::FakeHidBackend>(shared));
    std::unique_ptr<IFuser> fuser(loadNaiveFuser());
    fuser->addHandler(&handler);
    int commands = 0;
    QObject::connect(fuser.get(), &IFuser::selectCurrent, [&] { ++commands; });
    QObject::connect(fuser.get(), &IFuser::moveForward, [&] { ++commands; });
    handler.start();
    testing::waitUntil([&] { return handler.health() == DeviceHealth::Connected; });
    std::vector<double> lat;
    const char button = sip ? 0x01 : 0x02;
    for (int i = 0; i < reps; ++i) {
        const int before = commands;
        {
            std::lock_guard lock(shared->mutex);
            shared->pending.push_back({0, QByteArray(1, button) + QByteArray(3, 0)});
            shared->pending.push_back({80, QByteArray(4, 0)});
        }
        const int target = shared->delivered + 2;
        // Wait for the release report to leave the transport, then time from there.
        while (shared->delivered < target)
            std::this_thread::sleep_for(std::chrono::microseconds(50));
        const auto t0 = Clock::now();
        testing::waitUntil([&] { return commands > before; }, 3000);
        lat.push_back(msSince(t0) - (sip ? quietMs : 0));
        testing::spin(5);
    }
    handler.stop();
    return summarize(lat);
}

Stats eyeTribeLatency(int reps) {
    testing::FakeTrackerServer server;
    server.listen();
    eyetribe::EyeTribeHandler::Params p;
    p.server.host = QStringLiteral("127.0.0.1");
    p.server.port = server.port();
    p.smoothing = 0.0;
    eyetribe::EyeTribeHandler handler(p);
    std::unique_ptr<IFuser> fuser(loadNaiveFuser());
    fuser->addHandler(&handler);
    int points = 0;
    QObject::connect(fuser.get(), &IFuser::cursorCoordinates, [&](QPointF) { ++points; });
    handler.start();
    testing::waitUntil([&] { return handler.health() == DeviceHealth::Connected; });
    std::vector<double> lat;
    for (int i = 0; i < reps; ++i) {
        const int before = points;
        const auto t0 = Clock::now();
        server.sendFrame(1000 + i * 33, 7, 100 + i % 500, 200);
        testing::waitUntil([&] { return points > before; }, 2000);
        lat.push_back(msSince(t0));
    }
    return summarize(lat);
}

double thinkGearThroughput(const QByteArray &bytes, int rounds, std::uint64_t *packets) {
    mindwave::ThinkGearParser parser;
    std::vector<mindwave::ThinkGearPacket> out;
    out.reserve(170000);
    const auto t0 = Clock::now();
    for (int r = 0; r < rounds; ++r) {
        out.clear();
        parser.feed(bytes, out);
    }
    *packets = parser.stats().packets;
    return double(*packets) / (msSince(t0) / 1000.0);
}

double eyeTribeThroughput(int frames) {
    QByteArray stream;
    for (int i = 0; i < frames; ++i) {
        stream += QJsonDocument(testing::FakeTrackerServer::frameMessage(
                                    testing::FakeTrackerServer::frame(i * 33, 7, 500.5, 400.25)))
                      .toJson(QJsonDocument::Compact) +
                  '\n';
    }
    eyetribe::JsonStreamSplitter splitter;
    int parsed = 0;
    const auto t0 = Clock::now();
    for (const auto &json : splitter.feed(stream)) {
        if (auto r = eyetribe::TrackerReply::parse(json, nullptr))
            parsed += eyetribe::GazeFrame::fromValues(r->values).has_value();
    }
    return double(parsed) / (msSince(t0) / 1000.0);
}

double hidThroughput(int reports) {
    sippuff::HidReportDecoder decoder;
    sippuff::SipPuffStateMachine machine(sippuff::CommandTable::defaults(), {});
    std::vector<QByteArray> r{QByteArray("\x01\0\0\0", 4), QByteArray(4, 0),
                              QByteArray("\x02\0\0\0", 4), QByteArray(4, 0)};
    std::size_t commands = 0;
    const auto t0 = Clock::now();
    for (int i = 0; i < reports; ++i) {
        const std::int64_t t = std::int64_t(i) * 100;
        for (const auto &e : decoder.decode(r[std::size_t(i % 4)]))
            commands +=
                (e.pressed ? machine.press(e.breath, t) : machine.release(e.breath, t)).size();
    }
    const double rate = double(reports) / (msSince(t0) / 1000.0);
    return commands > 0 ? rate : 0.0;
}

} // namespace

int main(int argc, char **argv) {
    testing::ensureApp();
    log::setLevel(spdlog::level::err); // the handlers' info lines would swamp the table
    const int reps = argc > 1 ? std::max(10, std::atoi(argv[1])) : 200;

    QFile f(QStringLiteral(QUADROBOT_SHARED_DATA_DIR "/devices/mindwave/akloster_baseline.bytes"));
    const QByteArray baseline = f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();

    std::printf("Quadrobot device benchmark, %d repetitions per latency row\n\n", reps);
    std::printf("%-64s %6s %9s %9s %9s\n", "latency: device event -> NaiveFuser signal", "n",
                "median", "p99", "max");
    const auto row = [](const char *name, const Stats &s) {
        std::printf("%-64s %6zu %7.3f ms %6.3f ms %6.3f ms\n", name, s.n, s.median, s.p99, s.max);
    };
    row("MindWave: eSense packet written to pty -> selectCurrent", mindwaveLatency(reps));
    row("SipPuff: puff release report -> selectCurrent", sipPuffLatency(reps, false, 600));
    row("SipPuff: sip release report -> moveForward, minus 300 ms quiet",
        sipPuffLatency(std::max(10, reps / 4), true, 300));
    row("EyeTribe: frame written by server -> cursorCoordinates", eyeTribeLatency(reps));

    std::printf("\n%-64s %16s\n", "parser throughput", "rate");
    if (!baseline.isEmpty()) {
        std::uint64_t packets = 0;
        const double rate = thinkGearThroughput(baseline, 20, &packets);
        std::printf("%-64s %10.2f M/s  (%llu packets, akloster_baseline.bytes x20)\n",
                    "ThinkGear packets (parse + decode)", rate / 1e6,
                    static_cast<unsigned long long>(packets));
    }
    std::printf("%-64s %10.2f M/s\n", "HID reports (decode + fig. 3.5 state machine)",
                hidThroughput(4000000) / 1e6);
    std::printf("%-64s %10.3f M/s\n", "EyeTribe frames (split + JSON parse + frame)",
                eyeTribeThroughput(50000) / 1e6);
    return 0;
}
