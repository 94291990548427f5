// SPDX-License-Identifier: GPL-3.0-or-later
#include "gazefilter.h"
#include "trackerprotocol.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <gtest/gtest.h>

using namespace quadrobot::eyetribe;

namespace {
QJsonObject json(const QByteArray &line) {
    EXPECT_TRUE(line.endsWith('\n')) << "one JSON object per line";
    return QJsonDocument::fromJson(line).object();
}

// A real logged frame line (data/devices/eyetribe/NOTES.md): tracking lost, all zeros.
const QByteArray kLostFrame =
    R"({"category":"tracker","request":"get","statuscode":200,"values":{"frame":)"
    R"({"avg":{"x":0.0,"y":0.0},)"
    R"("fix":false,"lefteye":{"avg":{"x":3.0,"y":0.0},"pcenter":{"x":0.0,"y":0.0},"psize":0.0,)"
    R"("raw":{"x":0.0,"y":0.0}},"raw":{"x":0.0,"y":0.0},"righteye":{"avg":{"x":0.0,"y":0.0},)"
    R"("pcenter":{"x":0.0,"y":0.0},"psize":0.0,"raw":{"x":0.0,"y":0.0}},"state":16,)"
    R"("time":604571264,"timestamp":"2019-09-12 13:53:54.304"}}})";
} // namespace

TEST(TrackerApi, RequestsMatchTheApiReference) {
    const QJsonObject set = json(api::setPush());
    EXPECT_EQ(set["category"].toString(), "tracker");
    EXPECT_EQ(set["request"].toString(), "set");
    EXPECT_EQ(set["values"].toObject()["push"].toBool(), true);
    EXPECT_EQ(set["values"].toObject()["version"].toInt(), 1);
    EXPECT_EQ(json(api::heartbeat())["category"].toString(), "heartbeat");
    const QJsonObject start = json(api::calibrationStart(9));
    EXPECT_EQ(start["request"].toString(), "start");
    EXPECT_EQ(start["values"].toObject()["pointcount"].toInt(), 9);
    const QJsonObject ps = json(api::calibrationPointStart(192, 108));
    EXPECT_EQ(ps["values"].toObject()["x"].toInt(), 192);
    EXPECT_EQ(ps["values"].toObject()["y"].toInt(), 108);
    EXPECT_EQ(json(api::calibrationPointEnd())["request"].toString(), "pointend");
    EXPECT_EQ(json(api::get({"heartbeatinterval"}))["values"].toArray().first().toString(),
              "heartbeatinterval");
}

TEST(JsonStreamSplitter, SplitsLinesBackToBackAndTornObjects) {
    JsonStreamSplitter s;
    auto out = s.feed(R"({"a":1})"
                      "\n"
                      R"({"b":{"c":2}}{"d":3})"
                      "\n"
                      R"({"e":)");
    ASSERT_EQ(out.size(), 3u);
    EXPECT_EQ(out[1], R"({"b":{"c":2}})");
    EXPECT_EQ(out[2], R"({"d":3})");
    out = s.feed(R"("x"})"
                 "\n");
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0], R"({"e":"x"})");
}

TEST(JsonStreamSplitter, BracesInsideStringsDoNotSplit) {
    JsonStreamSplitter s;
    const auto out = s.feed(R"({"statusmessage":"bad } value \" {"})"
                            "\n");
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(QJsonDocument::fromJson(out[0]).object()["statusmessage"].toString(),
              R"(bad } value " {)");
}

TEST(JsonStreamSplitter, GarbageBetweenObjectsIsDiscarded) {
    JsonStreamSplitter s;
    const auto out = s.feed("xx]"
                            R"({"a":1})");
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(s.discarded(), 3);
}

TEST(TrackerReply, ParsesTheRealLostFrame) {
    QString error;
    const auto r = TrackerReply::parse(kLostFrame, &error);
    ASSERT_TRUE(r) << error.toStdString();
    EXPECT_EQ(r->statusCode, 200);
    const auto f = GazeFrame::fromValues(r->values);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->state, 16);
    EXPECT_FALSE(f->gazeTracked());
    EXPECT_EQ(f->timeMs, 604571264);
    EXPECT_EQ(f->timestamp, "2019-09-12 13:53:54.304");
}

TEST(TrackerReply, ParsesErrorWithStatusMessage) {
    QString error;
    const auto r =
        TrackerReply::parse(R"({"category":"tracker","request":"set","statuscode":400,)"
                            R"("values":{"statusmessage":"puss, not such value exists"}})",
                            &error);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->statusCode, 400);
    EXPECT_EQ(r->statusMessage(), "puss, not such value exists");
    EXPECT_FALSE(TrackerReply::parse("{not json", &error));
    EXPECT_FALSE(error.isEmpty());
}

TEST(CalibrationResult, ReadsPointsAndRatesQualityLikeEyeTribeUi) {
    const QJsonObject o =
        QJsonDocument::fromJson(
            R"({"result":true,"deg":0.62,"degl":0.6,"degr":0.7,"calibpoints":[{"state":2,)"
            R"("cp":{"x":10,"y":20},"mecp":{"x":12,"y":19},"acd":{"ad":0.5,"adl":0.4,"adr":0.6},)"
            R"("mepix":{"mep":15,"mepl":14,"mepr":16},)"
            R"("asdp":{"asd":5,"asdl":4,"asdr":6}}]})")
            .object();
    const auto r = CalibrationResult::fromJson(o);
    ASSERT_TRUE(r);
    EXPECT_TRUE(r->success);
    ASSERT_EQ(r->points.size(), 1u);
    EXPECT_EQ(r->points[0].target, QPointF(10, 20));
    EXPECT_DOUBLE_EQ(r->points[0].meanErrorPixels, 15);
    EXPECT_EQ(r->quality(), QString::fromUtf8("good (0.62°)"));
    CalibrationResult bad = *r;
    bad.degrees = 1.7;
    EXPECT_TRUE(bad.quality().startsWith("too inaccurate"));
    bad.success = false;
    EXPECT_TRUE(bad.quality().startsWith("failed"));
}

TEST(GazeMapper, MapsScreenToWindowAndDropsOutsidePoints) {
    GazeMapper m(0.0);
    m.setWindow(QRectF(100, 50, 800, 600));
    EXPECT_EQ(m.map({500, 350}), QPointF(400, 300));
    EXPECT_FALSE(m.map({50, 350})) << "left of the window";
    EXPECT_FALSE(m.map({500, 700})) << "below the window";
}

TEST(GazeMapper, SmoothingBlendsWithThePreviousPoint) {
    GazeMapper m(0.5);
    EXPECT_EQ(m.map({100, 100}), QPointF(100, 100));
    EXPECT_EQ(m.map({200, 100}), QPointF(150, 100));
    m.reset();
    EXPECT_EQ(m.map({200, 100}), QPointF(200, 100)) << "no smoothing across lost tracking";
}

TEST(BlinkDetector, ShortClosureIsABlinkLongOrTinyIsNot) {
    BlinkDetector b(50, 600);
    EXPECT_FALSE(b.process(1000, true));
    EXPECT_FALSE(b.process(1033, false));
    EXPECT_FALSE(b.process(1066, true)) << "one dropped frame (33 ms) is not a blink";
    EXPECT_FALSE(b.process(2000, false));
    EXPECT_FALSE(b.process(2100, false));
    EXPECT_EQ(b.process(2200, true), 200);
    EXPECT_FALSE(b.process(3000, false));
    EXPECT_FALSE(b.process(3700, true)) << "700 ms: looked away";
}

TEST(BlinkDetector, GapBeforeFirstGazeIsNotABlink) {
    BlinkDetector b(50, 600);
    EXPECT_FALSE(b.process(0, false));
    EXPECT_FALSE(b.process(200, true));
}
