// SPDX-License-Identifier: GPL-3.0-or-later
#include "autoscroll.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>

#include <gtest/gtest.h>

using namespace quadrobot;
using quadrobot::plugins::AutoScroll;

namespace {

void ensureApp() {
    static int argc = 1;
    static char name[] = "autoscroll_test";
    static char *argv[] = {name, nullptr};
    if (!QCoreApplication::instance())
        new QCoreApplication(argc, argv);
}

class AutoScrollTest : public ::testing::Test {
protected:
    void SetUp() override { ensureApp(); }
};

} // namespace

// Timing bounds are tolerant (the CI machine is shared): the lower bound is exact (a timer
// never fires early), the upper one allows for scheduling delays.
TEST_F(AutoScrollTest, EmitsMoveForwardAtTheConfiguredInterval) {
    AutoScroll scan({100, 0, 0, true});
    QSignalSpy spy(&scan, &IControlHandler::moveForward);
    QElapsedTimer clock;
    clock.start();
    scan.start();
    ASSERT_TRUE(spy.wait(2000));
    const qint64 first = clock.elapsed();
    EXPECT_GE(first, 99);
    EXPECT_LT(first, 400);
    while (spy.size() < 5 && clock.elapsed() < 5000)
        spy.wait(1000);
    ASSERT_EQ(spy.size(), 5);
    EXPECT_GE(clock.elapsed(), 5 * 99);
    EXPECT_EQ(scan.health(), DeviceHealth::Connected);
}

TEST_F(AutoScrollTest, AnySelectionRestartsTheInterval) {
    AutoScroll scan({300, 0, 0, true});
    QSignalSpy spy(&scan, &IControlHandler::moveForward);
    scan.start();
    QElapsedTimer clock;
    clock.start();
    QTest::qWait(200);
    // Another device selected something: the patient gets a full interval again.
    scan.onCommandForwarded({CommandType::SelectCurrent, {}});
    const qint64 resetAt = clock.elapsed();
    ASSERT_TRUE(spy.wait(2000));
    EXPECT_GE(clock.elapsed() - resetAt, 299);
    EXPECT_EQ(spy.size(), 1);
}

TEST_F(AutoScrollTest, FirstItemGetsExtraTime) {
    AutoScroll scan({100, 300, 0, true});
    QSignalSpy spy(&scan, &IControlHandler::moveForward);
    QElapsedTimer clock;
    clock.start();
    scan.start();
    ASSERT_TRUE(spy.wait(3000));
    EXPECT_GE(clock.elapsed(), 399);
    const qint64 firstAt = clock.elapsed();
    ASSERT_TRUE(spy.wait(3000));
    EXPECT_LT(clock.elapsed() - firstAt, 300); // later steps at the plain rate
}

TEST_F(AutoScrollTest, PausesAfterTheConfiguredStepsAndResumesOnAnyCommand) {
    AutoScroll scan({50, 0, 3, true});
    QSignalSpy spy(&scan, &IControlHandler::moveForward);
    scan.start();
    QElapsedTimer clock;
    clock.start();
    while (spy.size() < 3 && clock.elapsed() < 3000)
        spy.wait(500);
    ASSERT_EQ(spy.size(), 3);
    QTest::qWait(300);
    EXPECT_EQ(spy.size(), 3);
    EXPECT_TRUE(scan.paused());
    scan.onCommandForwarded({CommandType::MoveBackward, {}});
    EXPECT_FALSE(scan.paused());
    ASSERT_TRUE(spy.wait(2000));
    EXPECT_EQ(spy.size(), 4);
}

TEST_F(AutoScrollTest, DisabledScannerStaysQuiet) {
    AutoScroll scan({50, 0, 0, false});
    QSignalSpy spy(&scan, &IControlHandler::moveForward);
    scan.start();
    QTest::qWait(250);
    EXPECT_EQ(spy.size(), 0);
}
