// SPDX-License-Identifier: GPL-3.0-or-later
// Session recording and replay below the handlers (issue #13, part 3): each device plugin
// records its raw stream from the test's device simulator (ThinkGear bytes through a
// pseudo-terminal, Tracker Server messages from a fake server on loopback, HID reports
// through the hidapi seam); a second handler replays the recording through the same
// decoders, and must issue the same commands — at the original timing and fast.
#include "eyetribehandler.h"
#include "fakehid.h"
#include "faketrackerserver.h"
#include "mindwavehandler.h"
#include "ptypair.h"
#include "qtapp.h"
#include "sippuffhandler.h"
#include "thinkgearbytes.h"

#include "quadrobot/plugin/eventlog.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTextStream>
#include <QThread>

#include <gtest/gtest.h>

#include <set>
#include <thread>

using quadrobot::CommandType;
using quadrobot::DeviceHealth;
using quadrobot::EventLog;
using quadrobot::IControlHandler;
using quadrobot::devicekit::ReplayTiming;
using namespace quadrobot::testing;

/// gtest prints a QStringList as its words (ADL finds this next to QList).
inline void PrintTo(const QStringList &list, std::ostream *os) {
    *os << '{' << list.join(QStringLiteral(", ")).toStdString() << '}';
}

namespace {

/// The commands a handler issued, as text ("select", "cursor 640,400"), so two runs can be
/// compared in one assertion that prints both.
struct Commands {
    QStringList list;
    QString lastHealth;

    explicit Commands(IControlHandler *h) {
        QObject::connect(h, &IControlHandler::moveForward, [this] { list << "forward"; });
        QObject::connect(h, &IControlHandler::moveBackward, [this] { list << "backward"; });
        QObject::connect(h, &IControlHandler::selectCurrent, [this] { list << "select"; });
        QObject::connect(h, &IControlHandler::cursorCoordinates, [this](QPointF p) {
            list << QStringLiteral("cursor %1,%2").arg(p.x()).arg(p.y());
        });
        QObject::connect(h, &IControlHandler::healthChanged,
                         [this](DeviceHealth, const QString &m) { lastHealth = m; });
    }
    int count(const QString &c) const { return int(list.count(c)); }
};

/// A session folder with an open event stream; the recording goes next to it.
class SessionFolder {
public:
    SessionFolder() {
        m_events = m_dir.filePath(QStringLiteral("events-20261213-130000-000.jsonl"));
        EventLog::open(m_events, nullptr);
    }
    ~SessionFolder() { EventLog::close(); }
    QString recording(const QString &instance) const {
        return m_dir.filePath(QStringLiteral("devices-20261213-130000-000-%1.jsonl").arg(instance));
    }
    QString events() const { return m_events; }

private:
    QTemporaryDir m_dir;
    QString m_events;
};

bool replayDone(const Commands &c) {
    return c.lastHealth.contains(QStringLiteral("replay of"));
}

// ---------------------------------------------------------------- MindWave (ThinkGear)

quadrobot::mindwave::MindWaveHandler::Params mindWaveParams(const QString &port) {
    quadrobot::mindwave::MindWaveHandler::Params p;
    p.port = port;
    p.baud = 57600;
    p.commands.attentionThreshold = 70;
    p.commands.meditationThreshold = 70;
    p.commands.hysteresis = 10;
    // 400 ms refractory time: the session below has a rise inside it, so the replay only
    // matches if the recorded timing reaches the command logic.
    p.commands.refractoryMs = 400;
    p.dataTimeoutMs = 2000;
    p.backoffInitialMs = 50;
    p.backoffMaximumMs = 200;
    return p;
}

/// Plays a short headset session into the pty: selects, a move, one rise inside the
/// refractory time (no command), a corrupted packet, raw samples in between.
QStringList playHeadsetSession(PtyPair &pty, const Commands &live) {
    const auto send = [&](const QByteArray &b, int thenMs) {
        EXPECT_TRUE(pty.write(b));
        spin(thenMs);
    };
    send(eSensePacket(0, 20, 20) + rawPacket(5) + rawPacket(-7), 60);
    send(rawPacket(100) + eSensePacket(0, 85, 20), 60); // select
    send(eSensePacket(0, 20, 20), 60);                  // re-arm
    send(eSensePacket(0, 20, 90), 500);                 // 120 ms later: refractory
    send(eSensePacket(0, 20, 20) + rawPacket(1), 60);
    send(eSensePacket(0, 20, 95), 60); // forward
    QByteArray bad = eSensePacket(0, 99, 20);
    bad[6] = char(20); // a line error: checksum fails, no select
    send(bad, 500);
    send(eSensePacket(0, 20, 20), 60);
    send(eSensePacket(0, 88, 20), 200); // select
    EXPECT_TRUE(waitUntil([&] { return live.list.size() >= 3; }, 3000));
    return live.list;
}

class DeviceReplayTest : public ::testing::Test {
protected:
    void SetUp() override { ensureApp(); }
};

} // namespace

TEST_F(DeviceReplayTest, MindWaveReplayReproducesTheRecordedCommands) {
    PtyPair pty;
    ASSERT_TRUE(pty.isValid());
    SessionFolder session;
    QStringList original;
    {
        auto p = mindWaveParams(pty.slavePath());
        p.stream.record = true;
        quadrobot::mindwave::MindWaveHandler live(p);
        live.setInstanceId(QStringLiteral("eeg"));
        Commands commands(&live);
        live.start();
        original = playHeadsetSession(pty, commands);
        EXPECT_EQ(live.parserStats().checksumErrors, 1u);
    }
    ASSERT_EQ(original, (QStringList{"select", "forward", "select"}))
        << "the session itself did not go as planned";
    const QString file = session.recording(QStringLiteral("eeg"));
    ASSERT_TRUE(QFileInfo::exists(file));

    for (const auto timing : {ReplayTiming::Fast, ReplayTiming::Original}) {
        auto p = mindWaveParams(QStringLiteral("/dev/nonexistent"));
        p.stream.replayFile = file;
        p.stream.replayTiming = timing;
        quadrobot::mindwave::MindWaveHandler replay(p);
        Commands commands(&replay);
        QElapsedTimer clock;
        clock.start();
        replay.start();
        ASSERT_TRUE(waitUntil([&] { return replayDone(commands); }, 10000))
            << commands.lastHealth.toStdString();
        EXPECT_EQ(commands.list, original) << (timing == ReplayTiming::Fast ? "fast" : "original");
        EXPECT_EQ(replay.parserStats().checksumErrors, 1u); // the bad packet, as recorded
        if (timing == ReplayTiming::Original) {
            // Never sooner than the session took: the last chunk's recorded time (~1.4 s).
            const auto recording = quadrobot::devicekit::StreamRecording::load(file, {}, nullptr);
            ASSERT_TRUE(recording);
            EXPECT_GE(clock.elapsed(), recording->chunks.back().ms);
            EXPECT_GT(recording->chunks.back().ms, 1000);
        }
    }

    // After a "software change" (a stricter threshold) the same session gives what the
    // new version would have done, and the analyst compares the two runs: 85 no longer
    // selects, so no refractory time follows it and the meditation rise 120 ms later, which
    // the original session suppressed, now moves forward.
    auto p = mindWaveParams(QStringLiteral("/dev/nonexistent"));
    p.stream.replayFile = file;
    p.stream.replayTiming = ReplayTiming::Fast;
    p.commands.attentionThreshold = 86;
    quadrobot::mindwave::MindWaveHandler changed(p);
    Commands commands(&changed);
    changed.start();
    ASSERT_TRUE(waitUntil([&] { return replayDone(commands); }, 10000));
    EXPECT_EQ(commands.list, (QStringList{"forward", "forward", "select"}));
}

TEST_F(DeviceReplayTest, MindWaveRecordedBaselineReplaysPacketForPacket) {
    const QByteArray bytes = readFile(baselinePath());
    if (bytes.isEmpty())
        GTEST_SKIP() << "recorded stream not found: " << baselinePath().toStdString();
    PtyPair pty;
    ASSERT_TRUE(pty.isValid());
    SessionFolder session;
    auto p = mindWaveParams(pty.slavePath());
    p.commands.refractoryMs = 0;
    p.commands.attentionThreshold = 50; // the baseline's levels stay low; let some fire
    p.commands.meditationThreshold = 50;
    p.dataTimeoutMs = 10000;
    quadrobot::mindwave::ThinkGearStats recordedStats;
    QStringList original;
    {
        auto rp = p;
        rp.stream.record = true;
        quadrobot::mindwave::MindWaveHandler live(rp);
        live.setInstanceId(QStringLiteral("baseline"));
        Commands commands(&live);
        live.start();
        std::thread writer([&] {
            for (qsizetype i = 0; i < bytes.size(); i += 4096)
                pty.write(bytes.mid(i, 4096));
        });
        const bool all = waitUntil([&] { return live.parserStats().packets >= 165415; }, 60000);
        writer.join();
        ASSERT_TRUE(all) << live.parserStats().packets;
        recordedStats = live.parserStats();
        original = commands.list;
    }
    p.stream.replayFile = session.recording(QStringLiteral("baseline"));
    p.stream.replayTiming = ReplayTiming::Fast;
    quadrobot::mindwave::MindWaveHandler replay(p);
    Commands commands(&replay);
    QElapsedTimer clock;
    clock.start();
    replay.start();
    ASSERT_TRUE(waitUntil([&] { return replayDone(commands); }, 60000));
    const qint64 replayMs = clock.elapsed();
    EXPECT_EQ(replay.parserStats().packets, recordedStats.packets);
    EXPECT_EQ(replay.parserStats().packets, 165415u);
    EXPECT_EQ(replay.parserStats().checksumErrors, 0u);
    EXPECT_EQ(commands.list, original);
    EXPECT_FALSE(original.isEmpty());
    std::printf("baseline: %zu packets, %lld commands, recording %lld bytes for %lld stream "
                "bytes, fast replay %lld ms\n",
                size_t(replay.parserStats().packets), qlonglong(original.size()),
                qlonglong(QFileInfo(p.stream.replayFile).size()), qlonglong(bytes.size()),
                replayMs);
}

TEST_F(DeviceReplayTest, ABrokenRecordingLeavesTheDeviceUnavailableWithTheReason) {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("not-a-recording.jsonl"));
    QFile f(file);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("{\"v\":1,\"type\":\"session_started\"}\n");
    f.close();
    auto p = mindWaveParams(QStringLiteral("/dev/nonexistent"));
    p.stream.replayFile = file;
    quadrobot::mindwave::MindWaveHandler replay(p);
    replay.start();
    EXPECT_EQ(replay.health(), DeviceHealth::Unavailable);
    EXPECT_EQ(replay.healthMessage(),
              QStringLiteral("MindWave: cannot replay %1:1:1: not a Quadrobot device recording (no "
                             "\"format\":\"quadrobot-device-stream\" header)")
                  .arg(file));
}

// ---------------------------------------------------------------- EyeTribe (Tracker Server)

namespace {

quadrobot::eyetribe::EyeTribeHandler::Params eyeTribeParams(quint16 port) {
    quadrobot::eyetribe::EyeTribeHandler::Params p;
    p.server.host = QStringLiteral("127.0.0.1");
    p.server.port = port;
    p.server.backoffInitialMs = 50;
    p.server.backoffMaximumMs = 200;
    p.smoothing = 0.3; // the mapper's state must be rebuilt exactly for the points to match
    return p;
}

} // namespace

TEST_F(DeviceReplayTest, EyeTribeReplayReproducesCursorAndBlinks) {
    FakeTrackerServer server;
    ASSERT_TRUE(server.listen());
    SessionFolder session;
    QStringList original;
    {
        auto p = eyeTribeParams(server.port());
        p.stream.record = true;
        quadrobot::eyetribe::EyeTribeHandler live(p);
        live.setInstanceId(QStringLiteral("eyes"));
        live.setScreenGeometry(QRectF(0, 0, 1280, 800));
        Commands commands(&live);
        live.start();
        ASSERT_TRUE(waitUntil([&] { return live.health() == DeviceHealth::Connected; }));
        qint64 t = 1000;
        for (int i = 0; i < 8; ++i)
            server.sendFrame(t += 33, 7, 600 + 10 * i, 400 - 5 * i);
        for (int i = 0; i < 6; ++i) // 200 ms eyes closed: a blink
            server.sendFrame(t += 33, 16, 0, 0);
        server.sendFrame(t += 33, 7, 700, 300);
        server.sendFrame(t += 33, 7, 0, 0);      // "tracked" with no point: dropped
        server.sendFrame(t += 33, 7, 2000, 300); // off the window: dropped
        server.broadcast({{"category", "tracker"}, {"statuscode", 800}}); // calibration changed
        for (int i = 0; i < 30; ++i)                                      // 1 s away: no blink
            server.sendFrame(t += 33, 16, 0, 0);
        server.sendFrame(t += 33, 7, 100, 100);
        ASSERT_TRUE(waitUntil([&] {
            return commands.list.endsWith("cursor 100,100") || commands.list.size() >= 11;
        }));
        spin(50);
        original = commands.list;
    }
    ASSERT_EQ(original.count("select"), 1);
    ASSERT_GE(original.size(), 10);

    for (const auto timing : {ReplayTiming::Fast, ReplayTiming::Original}) {
        auto p = eyeTribeParams(1); // nothing listens there: the replay must not connect
        p.stream.replayFile = session.recording(QStringLiteral("eyes"));
        p.stream.replayTiming = timing;
        quadrobot::eyetribe::EyeTribeHandler replay(p);
        replay.setScreenGeometry(QRectF(0, 0, 1280, 800));
        Commands commands(&replay);
        bool wasTracking = false;
        QObject::connect(&replay, &IControlHandler::healthChanged,
                         [&](DeviceHealth h) { wasTracking |= h == DeviceHealth::Connected; });
        replay.start();
        ASSERT_TRUE(waitUntil([&] { return replayDone(commands); }, 10000));
        EXPECT_EQ(commands.list, original);
        EXPECT_TRUE(wasTracking) << "the recorded handshake did not reach the client";
    }
}

TEST_F(DeviceReplayTest, EyeTribeRecordedSessionReplaysFrameForFrame) {
    QFile f(QStringLiteral(QUADROBOT_SHARED_DATA_DIR
                           "/devices/eyetribe/lincolnpsychtech_example_data.csv"));
    if (!f.open(QIODevice::ReadOnly))
        GTEST_SKIP() << "recorded session not found";
    QTextStream in(&f);
    const QStringList header = in.readLine().split(',');
    const auto col = [&](const char *name) { return header.indexOf(QString::fromLatin1(name)); };
    std::set<qint64> seen;
    std::vector<QJsonObject> frames;
    while (!in.atEnd()) {
        const QStringList c = in.readLine().split(',');
        const qint64 time = c[col("time")].toLongLong();
        if (!seen.insert(time).second)
            continue;
        frames.push_back(FakeTrackerServer::frameMessage(
            FakeTrackerServer::frame(time, c[col("state")].toInt(), c[col("avg_x")].toDouble(),
                                     c[col("avg_y")].toDouble())));
    }
    ASSERT_EQ(frames.size(), 2244u);
    FakeTrackerServer server;
    ASSERT_TRUE(server.listen());
    SessionFolder session;
    QStringList original;
    {
        auto p = eyeTribeParams(server.port());
        p.stream.record = true;
        quadrobot::eyetribe::EyeTribeHandler live(p);
        live.setInstanceId(QStringLiteral("eyes"));
        live.setScreenGeometry(QRectF(0, 0, 1920, 1200));
        Commands commands(&live);
        live.start();
        ASSERT_TRUE(waitUntil([&] { return live.health() == DeviceHealth::Connected; }));
        for (const auto &msg : frames)
            server.broadcast(msg);
        // End marker: eyes away (the cursor smoothing restarts), then a point at 5,5.
        server.sendFrame(9000000000LL, 16, 0, 0);
        server.sendFrame(9000005000LL, 7, 5, 5);
        ASSERT_TRUE(waitUntil([&] { return commands.list.endsWith("cursor 5,5"); }, 20000));
        original = commands.list;
    }
    auto p = eyeTribeParams(1);
    p.stream.replayFile = session.recording(QStringLiteral("eyes"));
    p.stream.replayTiming = ReplayTiming::Fast;
    quadrobot::eyetribe::EyeTribeHandler replay(p);
    replay.setScreenGeometry(QRectF(0, 0, 1920, 1200));
    Commands commands(&replay);
    QElapsedTimer clock;
    clock.start();
    replay.start();
    ASSERT_TRUE(waitUntil([&] { return replayDone(commands); }, 20000));
    const qint64 replayMs = clock.elapsed();
    EXPECT_EQ(commands.list.size(), original.size());
    EXPECT_EQ(commands.list, original);
    EXPECT_GT(original.count("select"), 0);
    std::printf("EyeTribe session: %lld commands (%lld blinks) from a %lld-byte recording, "
                "fast replay %lld ms\n",
                qlonglong(original.size()), qlonglong(original.count("select")),
                qlonglong(QFileInfo(p.stream.replayFile).size()), replayMs);
}

// ---------------------------------------------------------------- SipPuff (HID reports)

TEST_F(DeviceReplayTest, SipPuffReplayReproducesTheRecordedCommands) {
    auto shared = std::make_shared<FakeHidBackend::Shared>();
    shared->devices = {FakeHidBackend::keyboard(), FakeHidBackend::breeze()};
    quadrobot::sippuff::SipPuffHandler::Params params;
    params.match.vendorId = 0x1234;
    params.match.productId = 0x0b12;
    params.backoffInitialMs = 30;
    params.backoffMaximumMs = 100;
    // Every recorded series: the rebound puff and the short twitch are rejected only by
    // their timing, so they test that the replay keeps it.
    std::vector<TimedReport> reports;
    for (const char *file :
         {"single_sip.txt", "sip_then_puff.txt", "double_sip.txt", "noisy_sip.txt", "puff.txt"}) {
        auto r = loadReports(QString::fromLatin1(file));
        ASSERT_FALSE(r.empty()) << file;
        r.front().delayMs += 700; // the quiet time between the series
        reports.insert(reports.end(), r.begin(), r.end());
    }
    SessionFolder session;
    QStringList original;
    {
        auto p = params;
        p.stream.record = true;
        quadrobot::sippuff::SipPuffHandler live(p, std::make_shared<FakeHidBackend>(shared));
        live.setInstanceId(QStringLiteral("breeze"));
        Commands commands(&live);
        live.start();
        {
            std::lock_guard lock(shared->mutex);
            shared->pending = reports;
        }
        ASSERT_TRUE(waitUntil([&] { return shared->delivered == int(reports.size()); }, 20000));
        spin(params.timing.quietMs + 200);
        live.stop();
        original = commands.list;
    }
    ASSERT_EQ(original,
              (QStringList{"forward", "forward", "select", "backward", "forward", "select"}))
        << "the session itself did not go as planned";

    for (const auto timing : {ReplayTiming::Fast, ReplayTiming::Original}) {
        auto p = params;
        p.stream.replayFile = session.recording(QStringLiteral("breeze"));
        p.stream.replayTiming = timing;
        auto nothing = std::make_shared<FakeHidBackend::Shared>(); // no device is opened
        quadrobot::sippuff::SipPuffHandler replay(p, std::make_shared<FakeHidBackend>(nothing));
        Commands commands(&replay);
        replay.start();
        ASSERT_TRUE(waitUntil([&] { return replayDone(commands); }, 20000));
        if (timing == ReplayTiming::Original)
            spin(params.timing.quietMs + 200); // the last series ends after its quiet time
        EXPECT_EQ(commands.list, original) << (timing == ReplayTiming::Fast ? "fast" : "original");
        EXPECT_EQ(nothing->opens, 0);
    }
}
