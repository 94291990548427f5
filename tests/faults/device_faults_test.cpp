// SPDX-License-Identifier: GPL-3.0-or-later
// Devices that disappear mid-stream and come back, inside a whole Application (real plugins
// from the build tree): the user is told what broke and what still works, auto-scan comes on
// as the fallback input when nothing scans, the device reconnects by itself, and the
// fallback goes away again.
#include "quadrobot/core/application.h"
#include "quadrobot/plugin/eventlog.h"

#include "faketrackerserver.h"
#include "ptypair.h"
#include "qt_test_env.h"
#include "yesno_app.h"
#include "../plugins/mindwave/thinkgearbytes.h"

#include <QFile>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTimer>

#include <gtest/gtest.h>

#include <atomic>

using namespace quadrobot;
using testing_env::waitFor;

namespace {

// The device under test next to a KeySwitch (the other input the user is pointed to).
std::unique_ptr<Application> startApp(const QTemporaryDir &dir, const QString &handlers) {
    return testing_env::startYesNoApp(
        dir, QStringLiteral("<handler plugin=\"KeySwitch\" id=\"switch\"/>") + handlers);
}

/// Counts the fallback scanner's steps that reached the screen, from the event stream.
class FallbackSteps {
public:
    FallbackSteps() {
        m_id = EventLog::addObserver([this](const QJsonObject &e) {
            if (e.value(QStringLiteral("type")).toString() == QLatin1String("command_forwarded") &&
                e.value(QStringLiteral("device")).toString() ==
                    QLatin1String(HandlerManager::kFallbackScanId))
                ++m_steps;
        });
    }
    ~FallbackSteps() { EventLog::removeObserver(m_id); }
    int steps() const { return m_steps; }

private:
    int m_id = -1;
    std::atomic<int> m_steps{0};
};

} // namespace

TEST(DeviceFaults, ThinkGearPtyClosedMidStreamEngagesAutoScanUntilTheHeadsetIsBack) {
    testing_env::ensureApp();
    QTemporaryDir dir;
    auto pty = std::make_unique<quadrobot::testing::PtyPair>();
    ASSERT_TRUE(pty->isValid());
    // A stable device path (as /dev/serial/by-id/...) pointing at whichever pty is plugged.
    const QString link = dir.filePath(QStringLiteral("ttyMindWave"));
    ASSERT_TRUE(QFile::link(pty->slavePath(), link));
    auto app = startApp(dir, QStringLiteral(R"(<handler plugin="MindWave" id="eeg">
        <param name="port" value="%1"/><param name="baud" value="57600"/>
        <param name="dongle" value="off"/></handler>)").arg(link));
    IControlHandler *eeg = app->handlers()->handler(QStringLiteral("eeg"));
    ASSERT_NE(eeg, nullptr);
    ASSERT_TRUE(waitFor([&] {
        pty->write(quadrobot::testing::eSensePacket(0, 20, 20));
        return eeg->health() == DeviceHealth::Connected;
    }));
    EXPECT_FALSE(app->handlers()->scanning());
    FallbackSteps steps;

    pty->close(); // unplugged mid-stream
    QFile::remove(link);
    ASSERT_TRUE(waitFor([&] { return eeg->health() == DeviceHealth::Lost; }, 5000));
    const QString alert = app->alert();
    EXPECT_TRUE(alert.contains(QStringLiteral("Keep going with switch"))) << alert.toStdString();
    EXPECT_TRUE(alert.contains(QStringLiteral("Auto-scan is on"))) << alert.toStdString();
    ASSERT_TRUE(waitFor([&] { return app->handlers()->fallbackScanEngaged(); }, 1000));
    // The highlight moves by itself: the patient can select with the switch.
    EXPECT_TRUE(waitFor([&] { return steps.steps() >= 1; },
                        HandlerManager::kFallbackScanIntervalMs + 1500));

    pty = std::make_unique<quadrobot::testing::PtyPair>(); // plugged back in
    ASSERT_TRUE(QFile::link(pty->slavePath(), link));
    ASSERT_TRUE(waitFor(
        [&] {
            pty->write(quadrobot::testing::eSensePacket(0, 20, 20));
            return eeg->health() == DeviceHealth::Connected;
        },
        15000))
        << eeg->healthMessage().toStdString();
    EXPECT_TRUE(waitFor([&] { return !app->handlers()->fallbackScanEngaged(); }, 1000));
    EXPECT_FALSE(app->alert().contains(QStringLiteral("eeg"))) << app->alert().toStdString();
}

TEST(DeviceFaults, EyeTribeServerGoneMidStreamEngagesAutoScanAndReconnects) {
    testing_env::ensureApp();
    QTemporaryDir dir;
    quadrobot::testing::FakeTrackerServer server;
    ASSERT_TRUE(server.listen());
    const quint16 port = server.port();
    auto app = startApp(dir, QStringLiteral(R"(<handler plugin="EyeTribe" id="eyes">
        <param name="host" value="127.0.0.1"/><param name="port" value="%1"/></handler>)")
                                 .arg(port));
    IControlHandler *eyes = app->handlers()->handler(QStringLiteral("eyes"));
    ASSERT_NE(eyes, nullptr);
    qint64 frameTime = 1000;
    QTimer frames; // the tracker's 30 Hz frame stream
    QObject::connect(&frames, &QTimer::timeout, [&] {
        frameTime += 33;
        server.sendFrame(frameTime, 7, 300, 200);
    });
    frames.start(33);
    ASSERT_TRUE(waitFor([&] { return eyes->health() == DeviceHealth::Connected; }, 5000))
        << eyes->healthMessage().toStdString();
    FallbackSteps steps;

    server.close(); // EyeTribe Server quit: socket closed, nothing listening
    ASSERT_TRUE(waitFor([&] {
        return eyes->health() == DeviceHealth::Lost || eyes->health() == DeviceHealth::Unavailable;
    }, 5000));
    EXPECT_TRUE(app->alert().contains(QStringLiteral("Keep going with switch")))
        << app->alert().toStdString();
    ASSERT_TRUE(waitFor([&] { return app->handlers()->fallbackScanEngaged(); }, 1000));
    EXPECT_TRUE(waitFor([&] { return steps.steps() >= 1; },
                        HandlerManager::kFallbackScanIntervalMs + 1500));

    ASSERT_TRUE(server.listen(port)); // server restarted
    ASSERT_TRUE(waitFor([&] { return eyes->health() == DeviceHealth::Connected; }, 15000))
        << eyes->healthMessage().toStdString();
    EXPECT_TRUE(waitFor([&] { return !app->handlers()->fallbackScanEngaged(); }, 1000));
}

TEST(DeviceFaults, AConfiguredScannerIsNotDoubledWhenADeviceIsLost) {
    testing_env::ensureApp();
    QTemporaryDir dir;
    auto app = startApp(dir, QStringLiteral(R"(<handler plugin="AutoScroll" id="scan"/>
        <handler plugin="MindWave" id="eeg"><param name="port" value="/dev/ttyNoSuchHeadset"/>
        </handler>)"));
    IControlHandler *eeg = app->handlers()->handler(QStringLiteral("eeg"));
    ASSERT_NE(eeg, nullptr);
    ASSERT_TRUE(waitFor([&] { return eeg->health() == DeviceHealth::Unavailable; }));
    QTest::qWait(50);
    EXPECT_TRUE(app->handlers()->scanning());
    EXPECT_FALSE(app->handlers()->fallbackScanEngaged());
}
