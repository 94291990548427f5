// SPDX-License-Identifier: GPL-3.0-or-later
// The EyeTribe handler against a fake Tracker Server on a loopback port: handshake,
// heartbeats, frames, notifications, failures, and the recorded session replayed.
#include "eyetribehandler.h"

#include "faketrackerserver.h"
#include "qtapp.h"

#include <QFile>
#include <QTextStream>
#include <QThread>

#include <gtest/gtest.h>

#include <set>

using quadrobot::CommandType;
using quadrobot::DeviceHealth;
using quadrobot::IControlHandler;
using namespace quadrobot::eyetribe;
using namespace quadrobot::testing;

namespace {

class EyeTribeHandlerTest : public ::testing::Test {
protected:
    void SetUp() override {
        ensureApp();
        ASSERT_TRUE(m_server.listen());
        m_params.server.host = QStringLiteral("127.0.0.1");
        m_params.server.port = m_server.port();
        m_params.server.backoffInitialMs = 50;
        m_params.server.backoffMaximumMs = 200;
        m_params.smoothing = 0.0;
    }

    std::unique_ptr<EyeTribeHandler> makeHandler() {
        auto h = std::make_unique<EyeTribeHandler>(m_params);
        QObject::connect(h.get(), &IControlHandler::cursorCoordinates,
                         [this](QPointF p) { m_cursor.push_back(p); });
        QObject::connect(h.get(), &IControlHandler::selectCurrent, [this] { ++m_selects; });
        QObject::connect(h.get(), &IControlHandler::healthChanged,
                         [this](DeviceHealth d, const QString &) { m_health.push_back(d); });
        return h;
    }

    std::unique_ptr<EyeTribeHandler> connectedHandler() {
        auto h = makeHandler();
        h->start();
        EXPECT_TRUE(waitUntil([&] { return h->health() == DeviceHealth::Connected; }))
            << h->healthMessage().toStdString();
        return h;
    }

    FakeTrackerServer m_server;
    EyeTribeHandler::Params m_params;
    std::vector<QPointF> m_cursor;
    int m_selects = 0;
    std::vector<DeviceHealth> m_health;
};

} // namespace

TEST_F(EyeTribeHandlerTest, SetsPushModeAndReportsTracking) {
    auto h = connectedHandler();
    EXPECT_EQ(h->healthMessage(), QStringLiteral("EyeTribe: tracking"));
    ASSERT_FALSE(m_server.requests.empty());
    const QJsonObject first = m_server.requests.front();
    EXPECT_EQ(first["category"].toString(), "tracker");
    EXPECT_EQ(first["request"].toString(), "set");
    EXPECT_EQ(first["values"].toObject()["push"].toBool(), true);
    EXPECT_EQ(first["values"].toObject()["version"].toInt(), 1);
}

TEST_F(EyeTribeHandlerTest, SendsHeartbeatsAtTheServersInterval) {
    m_server.heartbeatIntervalMs = 100;
    auto h = connectedHandler();
    spin(100);
    EXPECT_EQ(h->client().heartbeatIntervalMs(), 100);
    const int before = m_server.heartbeats;
    spin(1000);
    const int beats = m_server.heartbeats - before;
    EXPECT_GE(beats, 8) << "about one per 100 ms";
    EXPECT_LE(beats, 12);
}

TEST_F(EyeTribeHandlerTest, TrackedFramesMoveTheCursorInWindowCoordinates) {
    auto h = connectedHandler();
    h->setScreenGeometry(QRectF(100, 50, 1280, 800));
    m_server.sendFrame(1000, 7, 500, 350);
    m_server.sendFrame(1033, 7, 600, 450);
    ASSERT_TRUE(waitUntil([&] { return m_cursor.size() == 2; }));
    EXPECT_EQ(m_cursor[0], QPointF(400, 300));
    EXPECT_EQ(m_cursor[1], QPointF(500, 400));
}

TEST_F(EyeTribeHandlerTest, LostFramesNeverMoveTheCursor) {
    auto h = connectedHandler();
    m_server.sendFrame(1000, 16, 0, 0); // tracking lost, zeros
    m_server.sendFrame(1033, 4, 0, 0);  // presence only
    m_server.sendFrame(1066, 8, 0, 0);  // tracking failed
    m_server.sendFrame(1100, 7, 640, 400);
    ASSERT_TRUE(waitUntil([&] { return !m_cursor.empty(); }));
    spin(50);
    ASSERT_EQ(m_cursor.size(), 1u);
    EXPECT_EQ(m_cursor[0], QPointF(640, 400));
}

TEST_F(EyeTribeHandlerTest, TrackedFrameWithZeroPointDoesNotMoveTheCursor) {
    auto h = connectedHandler();
    m_server.sendFrame(1000, 7, 640, 400);
    m_server.sendFrame(1033, 7, 0, 0); // seen in the recorded session
    m_server.sendFrame(1066, 7, 650, 410);
    ASSERT_TRUE(waitUntil([&] { return m_cursor.size() == 2; }));
    spin(30);
    EXPECT_EQ(m_cursor, (std::vector<QPointF>{{640, 400}, {650, 410}}));
}

TEST_F(EyeTribeHandlerTest, BlinkSelectsOnceLongClosureDoesNot) {
    auto h = connectedHandler();
    qint64 t = 1000;
    for (int i = 0; i < 5; ++i)
        m_server.sendFrame(t += 33, 7, 640, 400);
    for (int i = 0; i < 6; ++i) // 200 ms eyes closed
        m_server.sendFrame(t += 33, 16, 0, 0);
    m_server.sendFrame(t += 33, 7, 640, 400);
    ASSERT_TRUE(waitUntil([&] { return m_selects == 1; }));
    for (int i = 0; i < 30; ++i) // 1 s away
        m_server.sendFrame(t += 33, 16, 0, 0);
    m_server.sendFrame(t += 33, 7, 640, 400);
    spin(100);
    EXPECT_EQ(m_selects, 1);
}

TEST_F(EyeTribeHandlerTest, BlinkSelectCanBeSwitchedOff) {
    m_params.blinkSelect = false;
    auto h = connectedHandler();
    m_server.sendFrame(1000, 7, 640, 400);
    m_server.sendFrame(1100, 16, 0, 0);
    m_server.sendFrame(1300, 7, 640, 400);
    ASSERT_TRUE(waitUntil([&] { return m_cursor.size() == 2; }));
    EXPECT_EQ(m_selects, 0);
}

TEST_F(EyeTribeHandlerTest, EyesNotFoundIsReportedAndClears) {
    auto h = connectedHandler();
    m_server.sendFrame(1000, 7, 640, 400);
    for (qint64 t = 1033; t < 3500; t += 33)
        m_server.sendFrame(t, 4, 0, 0);
    ASSERT_TRUE(waitUntil([&] { return h->health() == DeviceHealth::PoorSignal; }));
    EXPECT_TRUE(h->healthMessage().contains("eyes not found"));
    m_server.sendFrame(3600, 7, 640, 400);
    ASSERT_TRUE(waitUntil([&] { return h->health() == DeviceHealth::Connected; }));
}

TEST_F(EyeTribeHandlerTest, UncalibratedTrackerAsksForCalibrationUntil800) {
    m_server.isCalibrated = false;
    auto h = makeHandler();
    h->start();
    ASSERT_TRUE(waitUntil([&] { return h->health() == DeviceHealth::PoorSignal; }));
    EXPECT_EQ(h->healthMessage(), QStringLiteral("EyeTribe: not calibrated — run the calibration"));
    m_server.isCalibrated = true;
    m_server.notify(800);
    ASSERT_TRUE(waitUntil([&] { return h->health() == DeviceHealth::Connected; }));
}

TEST_F(EyeTribeHandlerTest, TrackerStateChangeNotificationIsFollowed) {
    auto h = connectedHandler();
    m_server.trackerState = 1;
    m_server.notify(802);
    ASSERT_TRUE(waitUntil([&] { return h->health() == DeviceHealth::Unavailable; }));
    EXPECT_TRUE(h->healthMessage().contains("tracker not connected"));
    m_server.trackerState = 0;
    m_server.notify(802);
    ASSERT_TRUE(waitUntil([&] { return h->health() == DeviceHealth::Connected; }));
    m_server.notify(801); // display change: re-read, stay connected
    spin(50);
    EXPECT_EQ(h->health(), DeviceHealth::Connected);
}

TEST_F(EyeTribeHandlerTest, RefusedPushModeIsReportedAndRetried) {
    m_server.setStatusCode = 500;
    auto h = makeHandler();
    h->start();
    ASSERT_TRUE(waitUntil([&] { return h->health() == DeviceHealth::Unavailable; }));
    EXPECT_TRUE(h->healthMessage().contains("refused push mode (500 set failed, internal error)"))
        << h->healthMessage().toStdString();
    m_server.setStatusCode = 200;
    ASSERT_TRUE(waitUntil([&] { return h->health() == DeviceHealth::Connected; }, 3000));
}

TEST_F(EyeTribeHandlerTest, DroppedConnectionIsLostAndReconnects) {
    auto h = connectedHandler();
    const quint16 port = m_server.port();
    m_server.close();
    ASSERT_TRUE(waitUntil([&] { return h->health() == DeviceHealth::Lost; }));
    EXPECT_TRUE(h->healthMessage().contains("connection to the tracker server lost"));
    spin(300); // refused reconnects while the server is down
    EXPECT_EQ(h->health(), DeviceHealth::Lost);
    ASSERT_TRUE(m_server.listen(port));
    ASSERT_TRUE(waitUntil([&] { return h->health() == DeviceHealth::Connected; }, 3000));
    m_server.sendFrame(5000, 7, 10, 20);
    EXPECT_TRUE(waitUntil([&] { return !m_cursor.empty(); }));
}

TEST_F(EyeTribeHandlerTest, StaleHeartbeatsAreDetected) {
    m_server.heartbeatIntervalMs = 100;
    auto h = connectedHandler();
    spin(100);
    m_server.answerHeartbeats = false; // server hung: socket open, nothing answered
    ASSERT_TRUE(waitUntil([&] { return h->health() == DeviceHealth::Lost; }, 2000));
    EXPECT_TRUE(h->healthMessage().contains("no reply from the server"));
    m_server.answerHeartbeats = true;
    ASSERT_TRUE(waitUntil([&] { return h->health() == DeviceHealth::Connected; }, 3000));
}

TEST_F(EyeTribeHandlerTest, NoServerIsUnavailable) {
    m_server.close();
    auto h = makeHandler();
    h->start();
    ASSERT_TRUE(waitUntil([&] { return h->health() == DeviceHealth::Unavailable; }));
    EXPECT_TRUE(h->healthMessage().contains("no tracker server at 127.0.0.1"));
    EXPECT_TRUE(h->healthMessage().contains("retrying in"));
}

// Recorded data: the LincolnPsychTech session (NOTES.md), each unique frame turned back
// into the exact server message and pushed through the fake server.
TEST_F(EyeTribeHandlerTest, RecordedSessionReplay) {
    QFile f(QStringLiteral(QUADROBOT_SHARED_DATA_DIR
                           "/devices/eyetribe/lincolnpsychtech_example_data.csv"));
    if (!f.open(QIODevice::ReadOnly))
        GTEST_SKIP() << "recorded session not found";
    QTextStream in(&f);
    const QStringList header = in.readLine().split(',');
    const auto col = [&](const char *name) { return header.indexOf(QString::fromLatin1(name)); };
    std::set<qint64> seen;
    std::vector<QJsonObject> frames;
    int tracked = 0, inWindow = 0, nullPoints = 0, blinks = 0;
    QPointF lastTracked;
    qint64 lostSince = -1; // tracker ms of the first untracked frame, -1 while tracked
    bool seenTracked = false;
    while (!in.atEnd()) {
        const QStringList c = in.readLine().split(',');
        const qint64 time = c[col("time")].toLongLong();
        if (!seen.insert(time).second)
            continue; // the recording client polled faster than 30 Hz: repeated frames
        const int state = c[col("state")].toInt();
        const double x = c[col("avg_x")].toDouble(), y = c[col("avg_y")].toDouble();
        frames.push_back(
            FakeTrackerServer::frameMessage(FakeTrackerServer::frame(time, state, x, y)));
        // The expected blinks, counted straight from the recording.
        if (state & 1) {
            ++tracked;
            // Real gaze leaves the screen now and then (x down to -67, y up to 3316 here);
            // the cursor only follows points inside the 1920x1200 window.
            // And 27 frames say "tracked" with avg exactly 0,0: no gaze point at all.
            if (x == 0 && y == 0) {
                ++nullPoints;
            } else if (x >= 0 && x <= 1920 && y >= 0 && y <= 1200) {
                ++inWindow;
                lastTracked = {x, y};
            }
            if (lostSince >= 0 && time - lostSince >= 50 && time - lostSince <= 600)
                ++blinks;
            lostSince = -1;
            seenTracked = true;
        } else if (seenTracked && lostSince < 0) {
            lostSince = time;
        }
    }
    ASSERT_EQ(frames.size(), 2244u);
    ASSERT_EQ(tracked, 2080);

    auto h = connectedHandler();
    h->setScreenGeometry(QRectF(0, 0, 1920, 1200));
    for (const auto &msg : frames)
        m_server.broadcast(msg);
    ASSERT_TRUE(waitUntil([&] { return int(m_cursor.size()) >= inWindow; }, 20000))
        << m_cursor.size();
    spin(50);
    EXPECT_EQ(int(m_cursor.size()), inWindow);
    EXPECT_LT(inWindow, tracked);
    EXPECT_EQ(nullPoints, 27);
    EXPECT_EQ(h->nullPoints(), nullPoints);
    EXPECT_EQ(m_cursor.back(), lastTracked);
    for (const auto &p : m_cursor)
        ASSERT_NE(p, QPointF(0, 0)) << "a lost frame reached the cursor";
    EXPECT_EQ(m_selects, blinks);
    EXPECT_GT(blinks, 0);
    std::printf("recorded session: %d tracked frames, %d in the window, %d blinks selected\n",
                tracked, inWindow, blinks);
}

TEST_F(EyeTribeHandlerTest, BlockedEventLoopIsNotMistakenForAStaleServer) {
    m_server.heartbeatIntervalMs = 100;
    auto h = connectedHandler();
    spin(100);
    // Our thread busy for 8 heartbeat intervals (a heavy screen loading): the server kept
    // answering, its replies are waiting in the socket.
    QThread::msleep(800);
    spin(300);
    EXPECT_EQ(h->health(), DeviceHealth::Connected) << h->healthMessage().toStdString();
}
