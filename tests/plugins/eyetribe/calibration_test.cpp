// SPDX-License-Identifier: GPL-3.0-or-later
// The calibration driver against the fake Tracker Server.
#include "calibration.h"

#include "faketrackerserver.h"
#include "qtapp.h"

#include <gtest/gtest.h>

using namespace quadrobot::eyetribe;
using namespace quadrobot::testing;

namespace {

class CalibrationTest : public ::testing::Test {
protected:
    void SetUp() override {
        ensureApp();
        ASSERT_TRUE(m_server.listen());
        TrackerClient::Params p;
        p.host = QStringLiteral("127.0.0.1");
        p.port = m_server.port();
        p.backoffInitialMs = 50;
        m_client = std::make_unique<TrackerClient>(p);
        m_client->start();
        ASSERT_TRUE(waitUntil([&] { return m_client->isReady(); }));
    }
    std::vector<QJsonObject> calibrationRequests() const {
        std::vector<QJsonObject> out;
        for (const auto &r : m_server.requests)
            if (r["category"].toString() == "calibration")
                out.push_back(r);
        return out;
    }

    FakeTrackerServer m_server;
    std::unique_ptr<TrackerClient> m_client;
};

CalibrationRun::Params fast() {
    return {20, 30};
}

} // namespace

TEST(CalibrationGrid, NinePointsInsetFromTheEdges) {
    const auto pts = CalibrationRun::gridPoints(3, 3, 1920, 1080);
    ASSERT_EQ(pts.size(), 9u);
    EXPECT_EQ(pts[0], QPointF(192, 108));
    EXPECT_EQ(pts[4], QPointF(960, 540));
    EXPECT_EQ(pts[8], QPointF(1728, 972));
}

TEST_F(CalibrationTest, NinePointRunFollowsTheProtocolAndReportsQuality) {
    CalibrationRun run(*m_client, fast());
    std::vector<int> shown;
    std::optional<CalibrationResult> result;
    QObject::connect(&run, &CalibrationRun::pointShown,
                     [&](int i, QPointF) { shown.push_back(i); });
    QObject::connect(&run, &CalibrationRun::finished,
                     [&](const CalibrationResult &r) { result = r; });
    const auto points = CalibrationRun::gridPoints(3, 3, 1920, 1080);
    ASSERT_TRUE(run.start(points));
    ASSERT_TRUE(waitUntil([&] { return result.has_value(); }, 5000));
    EXPECT_EQ(shown, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
    const auto reqs = calibrationRequests();
    ASSERT_EQ(reqs.size(), 1u + 2u * 9u);
    EXPECT_EQ(reqs[0]["request"].toString(), "start");
    EXPECT_EQ(reqs[0]["values"].toObject()["pointcount"].toInt(), 9);
    for (int i = 0; i < 9; ++i) {
        const auto &ps = reqs[std::size_t(1 + 2 * i)];
        EXPECT_EQ(ps["request"].toString(), "pointstart");
        EXPECT_EQ(ps["values"].toObject()["x"].toInt(), qRound(points[std::size_t(i)].x()));
        EXPECT_EQ(ps["values"].toObject()["y"].toInt(), qRound(points[std::size_t(i)].y()));
        EXPECT_EQ(reqs[std::size_t(2 + 2 * i)]["request"].toString(), "pointend");
    }
    EXPECT_TRUE(result->success);
    EXPECT_EQ(result->points.size(), 9u);
    EXPECT_EQ(result->quality(), QString::fromUtf8("good (0.62°)"));
    EXPECT_FALSE(run.isRunning());
}

TEST_F(CalibrationTest, RefusedStartFails) {
    m_server.calibrationStartStatus = 403;
    CalibrationRun run(*m_client, fast());
    QString failure;
    QObject::connect(&run, &CalibrationRun::failed, [&](const QString &m) { failure = m; });
    ASSERT_TRUE(run.start(CalibrationRun::gridPoints(3, 3, 1920, 1080)));
    ASSERT_TRUE(waitUntil([&] { return !failure.isEmpty(); }));
    EXPECT_TRUE(failure.contains("start refused (403 calibration not possible)"))
        << failure.toStdString();
}

TEST_F(CalibrationTest, TooFewPointsAreRefusedBeforeAsking) {
    CalibrationRun run(*m_client, fast());
    QString failure;
    QObject::connect(&run, &CalibrationRun::failed, [&](const QString &m) { failure = m; });
    EXPECT_FALSE(run.start(CalibrationRun::gridPoints(2, 3, 1920, 1080)));
    EXPECT_TRUE(failure.contains("at least 7"));
    EXPECT_TRUE(calibrationRequests().empty());
}

TEST_F(CalibrationTest, AbortSendsAbort) {
    CalibrationRun run(*m_client, {200, 200});
    int shown = 0;
    QObject::connect(&run, &CalibrationRun::pointShown, [&](int, QPointF) { ++shown; });
    ASSERT_TRUE(run.start(CalibrationRun::gridPoints(3, 3, 1920, 1080)));
    ASSERT_TRUE(waitUntil([&] { return shown == 1; }));
    run.abort();
    spin(100);
    EXPECT_EQ(calibrationRequests().back()["request"].toString(), "abort");
    EXPECT_FALSE(run.isRunning());
    spin(400);
    EXPECT_EQ(shown, 1) << "no more points after abort";
}

TEST_F(CalibrationTest, ServerGoneMidRunFails) {
    CalibrationRun run(*m_client, {100, 100});
    QString failure;
    QObject::connect(&run, &CalibrationRun::failed, [&](const QString &m) { failure = m; });
    ASSERT_TRUE(run.start(CalibrationRun::gridPoints(3, 3, 1920, 1080)));
    spin(50);
    m_server.dropClients();
    ASSERT_TRUE(waitUntil([&] { return !failure.isEmpty(); }));
    EXPECT_TRUE(failure.startsWith("calibration interrupted"));
}
