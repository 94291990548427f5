// SPDX-License-Identifier: GPL-3.0-or-later
// The MindWave handler end to end: real bytes through a pseudo-terminal opened by
// QSerialPort, commands and health observed on the handler's signals.
#include "mindwavehandler.h"

#include "ptypair.h"
#include "qtapp.h"
#include "thinkgearbytes.h"

#include "quadrobot/plugin/eventlog.h"

#include <QDir>
#include <QFile>
#include <QJsonObject>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <atomic>
#include <random>
#include <thread>

using quadrobot::CommandType;
using quadrobot::DeviceHealth;
using quadrobot::IControlHandler;
using quadrobot::mindwave::MindWaveHandler;
using namespace quadrobot::testing;

namespace {

struct Recorder {
    std::vector<CommandType> commands;
    std::vector<std::pair<DeviceHealth, QString>> health;

    explicit Recorder(IControlHandler *h) {
        QObject::connect(h, &IControlHandler::moveForward,
                         [this] { commands.push_back(CommandType::MoveForward); });
        QObject::connect(h, &IControlHandler::moveBackward,
                         [this] { commands.push_back(CommandType::MoveBackward); });
        QObject::connect(h, &IControlHandler::selectCurrent,
                         [this] { commands.push_back(CommandType::SelectCurrent); });
        QObject::connect(h, &IControlHandler::healthChanged,
                         [this](DeviceHealth d, const QString &m) { health.emplace_back(d, m); });
    }
    bool sawHealth(DeviceHealth d) const {
        for (const auto &[h, m] : health)
            if (h == d)
                return true;
        return false;
    }
};

/// What the handler wrote to the device, running the event loop (QSerialPort writes from it)
/// until at least one byte arrived or \a timeoutMs passed.
QByteArray readWritten(PtyPair &pty, int timeoutMs = 2000) {
    QByteArray got;
    waitUntil(
        [&] {
            got += pty.read(0);
            return !got.isEmpty();
        },
        timeoutMs);
    spin(30);
    return got + pty.read(0);
}

MindWaveHandler::Params fastParams(const QString &port, int baud = 57600) {
    MindWaveHandler::Params p;
    p.port = port;
    p.baud = baud;
    p.commands.attentionThreshold = 70;
    p.commands.meditationThreshold = 70;
    p.commands.hysteresis = 10;
    p.commands.refractoryMs = 0;
    p.dataTimeoutMs = 600;
    p.backoffInitialMs = 50;
    p.backoffMaximumMs = 200;
    return p;
}

class MindWaveHandlerTest : public ::testing::Test {
protected:
    void SetUp() override {
        ensureApp();
        ASSERT_TRUE(m_pty.isValid()) << "openpty failed";
    }
    PtyPair m_pty;
};

} // namespace

TEST_F(MindWaveHandlerTest, ESenseThroughSerialPortSelectsAndMovesForward) {
    MindWaveHandler handler(fastParams(m_pty.slavePath()));
    Recorder rec(&handler);
    handler.start();
    ASSERT_TRUE(m_pty.write(eSensePacket(0, 20, 20)));
    ASSERT_TRUE(waitUntil([&] { return handler.health() == DeviceHealth::Connected; }));
    EXPECT_EQ(handler.healthMessage(), QStringLiteral("MindWave headset: connected, signal good"));
    m_pty.write(rawPacket(12) + eSensePacket(0, 85, 20));
    ASSERT_TRUE(waitUntil([&] { return rec.commands.size() == 1; }));
    EXPECT_EQ(rec.commands[0], CommandType::SelectCurrent);
    m_pty.write(eSensePacket(0, 20, 20) + eSensePacket(0, 20, 90));
    ASSERT_TRUE(waitUntil([&] { return rec.commands.size() == 2; }));
    EXPECT_EQ(rec.commands[1], CommandType::MoveForward);
}

TEST_F(MindWaveHandlerTest, PoorSignalIsReportedAndBlocksCommands) {
    MindWaveHandler handler(fastParams(m_pty.slavePath()));
    Recorder rec(&handler);
    handler.start();
    m_pty.write(eSensePacket(0, 20, 20) + eSensePacket(55, 95, 95));
    ASSERT_TRUE(waitUntil([&] { return handler.health() == DeviceHealth::PoorSignal; }));
    EXPECT_EQ(handler.healthMessage(),
              QStringLiteral("MindWave headset: poor signal — keep still"));
    m_pty.write(eSensePacket(200, 95, 95));
    ASSERT_TRUE(waitUntil([&] { return handler.healthMessage().contains("no skin contact"); }));
    spin(100);
    EXPECT_TRUE(rec.commands.empty());
    m_pty.write(eSensePacket(0, 30, 30));
    ASSERT_TRUE(waitUntil([&] { return handler.health() == DeviceHealth::Connected; }));
}

TEST_F(MindWaveHandlerTest, CorruptedPacketNeverReachesTheScreen) {
    MindWaveHandler handler(fastParams(m_pty.slavePath()));
    Recorder rec(&handler);
    handler.start();
    m_pty.write(eSensePacket(0, 20, 20));
    ASSERT_TRUE(waitUntil([&] { return handler.parserStats().packets == 1; }));
    QByteArray bad = eSensePacket(0, 20, 20);
    bad[6] = char(99); // attention 20 -> 99 by a line error
    m_pty.write(bad + rawPacket(3));
    ASSERT_TRUE(waitUntil([&] { return handler.parserStats().packets == 2; }));
    EXPECT_EQ(handler.parserStats().checksumErrors, 1u);
    EXPECT_TRUE(rec.commands.empty());
}

TEST_F(MindWaveHandlerTest, RecordedBaselineThroughPtyMatchesDirectParse) {
    const QByteArray bytes = readFile(baselinePath());
    if (bytes.isEmpty())
        GTEST_SKIP() << "recorded stream not found";
    // The same bytes, parsed directly and through the serial port: nothing lost on the way.
    auto direct = fastParams(QStringLiteral("/nonexistent"));
    MindWaveHandler reference(direct);
    Recorder refRec(&reference);
    reference.handleBytes(bytes);

    auto p = fastParams(m_pty.slavePath());
    p.dataTimeoutMs = 5000;
    MindWaveHandler handler(p);
    Recorder rec(&handler);
    handler.start();
    ASSERT_TRUE(waitUntil([&] { return handler.health() == DeviceHealth::Starting; }));
    std::thread writer([&] {
        for (qsizetype i = 0; i < bytes.size(); i += 4096)
            m_pty.write(bytes.mid(i, 4096));
    });
    const bool all = waitUntil([&] { return handler.parserStats().packets >= 165415; }, 60000);
    writer.join();
    ASSERT_TRUE(all) << handler.parserStats().packets;
    EXPECT_EQ(handler.parserStats().packets, 165415u);
    EXPECT_EQ(handler.parserStats().checksumErrors, 0u);
    EXPECT_EQ(rec.commands, refRec.commands);
    EXPECT_FALSE(rec.commands.empty());
    EXPECT_TRUE(rec.sawHealth(DeviceHealth::PoorSignal)) << "the session has poor-signal spells";
}

TEST_F(MindWaveHandlerTest, DongleHandshakeAndStatus) {
    MindWaveHandler handler(fastParams(m_pty.slavePath(), 115200));
    Recorder rec(&handler);
    ASSERT_TRUE(handler.usesDongle());
    handler.start();
    EXPECT_EQ(readWritten(m_pty), QByteArray(1, char(0xC2))) << "auto-connect sent on open";
    m_pty.write(thinkGearPacket({0xD4, 0x01, 0x01}));
    ASSERT_TRUE(waitUntil([&] { return handler.healthMessage().contains("searching"); }));
    m_pty.write(thinkGearPacket({0xD1, 0x00}));
    ASSERT_TRUE(waitUntil([&] { return handler.health() == DeviceHealth::Unavailable; }));
    EXPECT_TRUE(handler.healthMessage().contains("switch the headset on"));
    EXPECT_EQ(readWritten(m_pty), QByteArray(1, char(0xC2))) << "dongle asked again";
    m_pty.write(thinkGearPacket({0xD0, 0x02, 0xAB, 0x01}));
    ASSERT_TRUE(waitUntil([&] { return handler.health() == DeviceHealth::Connected; }));
    EXPECT_EQ(handler.healthMessage(), QStringLiteral("MindWave dongle: headset AB01 connected"));
    m_pty.write(eSensePacket(0, 20, 20) + eSensePacket(0, 88, 20));
    ASSERT_TRUE(waitUntil([&] { return rec.commands.size() == 1; }));
    m_pty.write(thinkGearPacket({0xD2, 0x02, 0xAB, 0x01}));
    ASSERT_TRUE(waitUntil([&] { return handler.health() == DeviceHealth::Lost; }));
    EXPECT_EQ(readWritten(m_pty), QByteArray(1, char(0xC2))) << "reconnect requested";
}

TEST_F(MindWaveHandlerTest, NoDongleCommandAtHeadsetBaud) {
    MindWaveHandler handler(fastParams(m_pty.slavePath(), 57600));
    handler.start();
    EXPECT_TRUE(readWritten(m_pty, 300).isEmpty());
}

TEST_F(MindWaveHandlerTest, SilenceIsLostAndDataBringsItBack) {
    MindWaveHandler handler(fastParams(m_pty.slavePath()));
    handler.start();
    m_pty.write(eSensePacket(0, 20, 20));
    ASSERT_TRUE(waitUntil([&] { return handler.health() == DeviceHealth::Connected; }));
    ASSERT_TRUE(waitUntil([&] { return handler.health() == DeviceHealth::Lost; }, 3000));
    EXPECT_TRUE(handler.healthMessage().startsWith("MindWave headset: no data for 0.6 s"));
    spin(400); // the port is reopened after the back-off
    m_pty.write(eSensePacket(0, 20, 20));
    EXPECT_TRUE(waitUntil([&] { return handler.health() == DeviceHealth::Connected; }, 3000));
}

TEST_F(MindWaveHandlerTest, ReconnectsWhenTheDeviceComesBack) {
    // A stable device path (like /dev/serial/by-id/...) pointing at whichever pty is "plugged".
    QTemporaryDir dir;
    const QString link = dir.filePath(QStringLiteral("ttyMindWave"));
    ASSERT_TRUE(QFile::link(m_pty.slavePath(), link));
    MindWaveHandler handler(fastParams(link));
    Recorder rec(&handler);
    handler.start();
    m_pty.write(eSensePacket(0, 20, 20));
    ASSERT_TRUE(waitUntil([&] { return handler.health() == DeviceHealth::Connected; }));

    m_pty.close(); // unplugged
    QFile::remove(link);
    ASSERT_TRUE(waitUntil([&] { return handler.health() == DeviceHealth::Lost; }, 3000));
    spin(300); // a few failed reopen attempts while it is gone
    EXPECT_EQ(handler.health(), DeviceHealth::Lost);
    EXPECT_TRUE(handler.healthMessage().contains("retrying in"));

    PtyPair replugged;
    ASSERT_TRUE(QFile::link(replugged.slavePath(), link));
    // Keep sending until the handler has reopened the port and sees the data.
    const bool back = waitUntil(
        [&] {
            replugged.write(eSensePacket(0, 20, 20));
            return handler.health() == DeviceHealth::Connected;
        },
        5000);
    ASSERT_TRUE(back) << handler.healthMessage().toStdString();
    replugged.write(eSensePacket(0, 90, 20));
    EXPECT_TRUE(waitUntil([&] { return rec.commands.size() == 1; }));
}

TEST_F(MindWaveHandlerTest, MissingPortIsUnavailableAndRetried) {
    MindWaveHandler handler(fastParams(QStringLiteral("/dev/ttyNoSuchMindWave")));
    handler.start();
    EXPECT_EQ(handler.health(), DeviceHealth::Unavailable);
    EXPECT_TRUE(handler.healthMessage().contains("/dev/ttyNoSuchMindWave"));
    EXPECT_TRUE(handler.healthMessage().contains("retrying in 0.05 s"));
    EXPECT_TRUE(waitUntil([&] { return handler.healthMessage().contains("retrying in 0.1 s"); }))
        << "back-off grows";
    EXPECT_TRUE(waitUntil([&] { return handler.healthMessage().contains("retrying in 0.2 s"); }))
        << "up to its maximum";
}

TEST_F(MindWaveHandlerTest, RandomBytesThroughThePortNeverProduceCommands) {
    MindWaveHandler handler(fastParams(m_pty.slavePath()));
    Recorder rec(&handler);
    handler.start();
    std::mt19937 rng(7);
    QByteArray noise(256 * 1024, Qt::Uninitialized);
    for (auto &c : noise)
        c = char(rng() & 0xFF);
    std::thread writer([&] { m_pty.write(noise); });
    waitUntil([&] { return handler.parserStats().bytes >= std::uint64_t(noise.size()); }, 20000);
    writer.join();
    EXPECT_EQ(handler.parserStats().bytes, std::uint64_t(noise.size()));
    EXPECT_TRUE(rec.commands.empty());
}

TEST_F(MindWaveHandlerTest, HealthChangesAreReportedWithAHumanMessage) {
    // The HandlerManager turns every healthChanged() into a device_health event and the
    // alert banner (tests/app/core/handlermanager_test.cpp); here: what the handler says.
    std::vector<std::pair<DeviceHealth, QString>> changes;
    {
        MindWaveHandler handler(fastParams(m_pty.slavePath()));
        handler.setInstanceId(QStringLiteral("eeg1"));
        QObject::connect(&handler, &quadrobot::IControlHandler::healthChanged,
                         [&](DeviceHealth h, const QString &m) { changes.emplace_back(h, m); });
        handler.start();
        m_pty.write(eSensePacket(0, 20, 20) + eSensePacket(120, 20, 20));
        waitUntil([&] { return handler.health() == DeviceHealth::PoorSignal; });
    }
    ASSERT_GE(changes.size(), 2u);
    EXPECT_EQ(changes.back().first, DeviceHealth::PoorSignal);
    EXPECT_EQ(changes.back().second, QStringLiteral("MindWave headset: poor signal — keep still"));
    EXPECT_EQ(changes[changes.size() - 2].first, DeviceHealth::Connected);
}

TEST_F(MindWaveHandlerTest, SilenceFromTheStartIsUnavailableNotLost) {
    MindWaveHandler handler(fastParams(m_pty.slavePath()));
    handler.start();
    ASSERT_TRUE(waitUntil([&] { return handler.health() == DeviceHealth::Unavailable; }, 3000));
    EXPECT_TRUE(handler.healthMessage().startsWith("MindWave headset: no data for 0.6 s"));
}
