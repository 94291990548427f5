// SPDX-License-Identifier: GPL-3.0-or-later
// The gesture logic on recorded feature traces: the measured frames of real clips
// (tests/plugins/facegesture/traces/, made with `face_eval --save-frames` from
// ../shared/data/face/clips; README there) replayed through the handler's replay path, which
// runs exactly the live gesture logic, head pointer and health, without video or threads.
#include "facegesturehandler.h"
#include "faceparams.h"
#include "gestureengine.h"
#include "labels.h"
#include "scoring.h"

#include "qtapp.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryFile>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace quadrobot;
using namespace quadrobot::facegesture;

namespace {

QString trace(const char *name) {
    return QStringLiteral(QUADROBOT_SOURCE_DIR "/tests/plugins/facegesture/traces/") +
           QLatin1String(name);
}

struct TraceRun {
    std::vector<eval::Firing> firings;
    std::vector<QString> commands;
    std::vector<std::pair<qint64, std::array<double, kGestureCount>>> values; ///< per frame
    std::vector<qint64> pointerFrames; ///< frames on which the pointer moved
    std::vector<std::pair<DeviceHealth, QString>> health;
    qint64 frames = 0;
};

TraceRun replay(const char *name, QVariantMap params = {}) {
    quadrobot::testing::ensureApp();
    params.insert(QStringLiteral("replay"), trace(name));
    params.insert(QStringLiteral("replayTiming"), QStringLiteral("fast"));
    QString error;
    auto p = FaceParams::fromMap(params, &error);
    EXPECT_TRUE(p) << error.toStdString();
    TraceRun run;
    if (!p)
        return run;
    FaceGestureHandler h(*p);
    h.setInstanceId(QStringLiteral("face"));
    bool done = false;
    QObject::connect(&h, &FaceGestureHandler::gestureFired,
                     [&](const QString &g, const QString &, qint64 frame, qint64 t) {
                         run.firings.push_back({*parseGestureKey(g), frame, t});
                     });
    QObject::connect(&h, &IControlHandler::moveForward,
                     [&] { run.commands.push_back(QStringLiteral("moveForward")); });
    QObject::connect(&h, &IControlHandler::selectCurrent,
                     [&] { run.commands.push_back(QStringLiteral("selectCurrent")); });
    QObject::connect(&h, &IControlHandler::cursorCoordinates,
                     [&](QPointF) { run.pointerFrames.push_back(h.lastFrame().index); });
    QObject::connect(&h, &FaceGestureHandler::frameProcessed, [&] {
        run.values.emplace_back(h.lastFrame().index, h.engine().values());
    });
    QObject::connect(&h, &IControlHandler::healthChanged,
                     [&](DeviceHealth health, const QString &m) { run.health.emplace_back(health, m); });
    QObject::connect(&h, &FaceGestureHandler::sourceFinished, [&] { done = true; });
    h.start();
    EXPECT_TRUE(quadrobot::testing::waitUntil([&] { return done; }, 30000));
    run.frames = h.frames();
    return run;
}

/// The labels of \a clip that start at or after frame \a from (where the trace starts).
std::vector<eval::LabelledEvent> labelsOf(const char *clip, qint64 from = 0) {
    QString error;
    const auto all = eval::readLabels(QStringLiteral(QUADROBOT_SOURCE_DIR
                                                     "/tests/plugins/facegesture/traces/labels.csv"),
                                      &error);
    EXPECT_TRUE(all) << error.toStdString();
    std::vector<eval::LabelledEvent> out;
    for (const auto &e : *all) {
        if (e.clip == QLatin1String(clip) && e.firstFrame >= from)
            out.push_back(e);
    }
    return out;
}

double valueAt(const TraceRun &r, qint64 frame, Gesture g) {
    for (const auto &[f, v] : r.values) {
        if (f == frame)
            return v[static_cast<std::size_t>(g)];
    }
    return NAN;
}

} // namespace

TEST(RecordedTraces, LongClosuresSelectNaturalBlinksDoNot) {
    // lp_d9 from frame 360: four deliberate closures of 0.4 s (379-390, 422-430, 521-533,
    // 554-566) and natural blinks of 2-7 frames; the man wears glasses.
    const TraceRun r = replay("lp_d9_from360.jsonl");
    ASSERT_GT(r.frames, 200);
    eval::ClipRun run{QStringLiteral("lp_d9.mp4"), 30, r.frames + 360, r.firings};
    const auto s = eval::scoreClip(run, labelsOf("lp_d9.mp4", 360), EngineParams{});
    const auto &eyes = s.gestures[static_cast<std::size_t>(Gesture::EyesClosed)];
    EXPECT_EQ(eyes.expected, 3); // 422-430 is 300 ms: either way is right
    EXPECT_EQ(eyes.hits, 3);
    EXPECT_EQ(s.falseCommands(), 0);
    for (const double l : eyes.latenciesMs)
        EXPECT_LT(std::abs(l), 100) << "command within 100 ms of onset + 300 ms";
}

TEST(RecordedTraces, EyeClosureIsTheInvertedOpennessOfBothEyes) {
    const TraceRun r = replay("lp_d9_from360.jsonl");
    // The aspect ratio and the dark band fall as the eyes close; the eyesClosed value rises.
    EXPECT_GT(valueAt(r, 385, Gesture::EyesClosed), 0.35);  // inside 379-390
    EXPECT_GT(valueAt(r, 560, Gesture::EyesClosed), 0.35);  // inside 554-566
    EXPECT_LT(valueAt(r, 405, Gesture::EyesClosed), 0.12);  // open, between closures
    // Brows raised with the eyes opened wide (459-483): more open than usual, the value goes
    // below zero, never near the threshold.
    for (qint64 f = 462; f <= 480; ++f)
        EXPECT_LT(valueAt(r, f, Gesture::EyesClosed), 0.1) << f;
}

TEST(RecordedTraces, BothEyesIgnoresAWinkEitherEyeSelectsOnIt) {
    // ef_righteyewink: the eye on the right of the picture stays closed for 38 frames while
    // the other squints.
    const TraceRun both = replay("ef_righteyewink.jsonl");
    EXPECT_TRUE(both.commands.empty());
    const TraceRun either = replay("ef_righteyewink.jsonl", {{QStringLiteral("eyes"), QStringLiteral("either")}});
    ASSERT_EQ(either.commands.size(), 1u);
    EXPECT_EQ(either.commands[0], QStringLiteral("selectCurrent"));
    ASSERT_EQ(either.firings.size(), 1u);
    EXPECT_GE(either.firings[0].frame, 16);
    EXPECT_LE(either.firings[0].frame, 53);
}

TEST(RecordedTraces, MouthOpensAreRulesNotNumbers) {
    // lp_d18: two wide mouth opens (63-97, 117-155).
    const TraceRun r = replay("lp_d18.jsonl");
    EXPECT_EQ(r.commands, (std::vector<QString>{QStringLiteral("moveForward"),
                                                QStringLiteral("moveForward")}));
    // Off: nothing; a minimum duration longer than either open: nothing; held back by a
    // refractory time longer than the gap between them: one.
    EXPECT_TRUE(replay("lp_d18.jsonl", {{QStringLiteral("mouthOpenCommand"), QStringLiteral("off")}})
                    .commands.empty());
    EXPECT_TRUE(replay("lp_d18.jsonl", {{QStringLiteral("mouthOpenDuration"), QStringLiteral("2000")}})
                    .commands.empty());
    EXPECT_EQ(replay("lp_d18.jsonl", {{QStringLiteral("mouthOpenRefractory"), QStringLiteral("5000")}})
                  .commands.size(),
              1u);
    // Mapped to another command.
    const TraceRun back = replay("lp_d18.jsonl", {{QStringLiteral("mouthOpenCommand"), QStringLiteral("selectCurrent")}});
    EXPECT_EQ(back.commands, (std::vector<QString>{QStringLiteral("selectCurrent"),
                                                   QStringLiteral("selectCurrent")}));
}

TEST(RecordedTraces, ThePointerWaitsWhileAGestureIsOnItsWay) {
    const TraceRun r = replay("lp_d18.jsonl");
    ASSERT_FALSE(r.pointerFrames.empty());
    const double threshold =
        EngineParams::defaultRules()[static_cast<std::size_t>(Gesture::MouthOpen)].threshold;
    int moving = 0;
    for (const qint64 f : r.pointerFrames) {
        // No pointer move on a frame where the open mouth was past half its threshold.
        EXPECT_LT(valueAt(r, f, Gesture::MouthOpen), 0.5 * threshold) << "frame " << f;
        ++moving;
    }
    EXPECT_GT(moving, 10);
    // And with the pointer off there is none at all.
    EXPECT_TRUE(replay("lp_d18.jsonl", {{QStringLiteral("pointer"), QStringLiteral("false")}})
                    .pointerFrames.empty());
}

TEST(RecordedTraces, ACoveredFaceGivesNoCommandAndSaysSo) {
    // ef_pointrightwithleft: an arm across the face; every gesture switched on.
    QVariantMap all{{QStringLiteral("fallbackAfter"), QStringLiteral("300")}};
    for (Gesture g : kAllGestures)
        all.insert(gestureKey(g) + QStringLiteral("Command"), QStringLiteral("selectCurrent"));
    const TraceRun r = replay("ef_pointrightwithleft.jsonl", all);
    EXPECT_TRUE(r.commands.empty());
    bool told = false, lost = false;
    for (const auto &[h, m] : r.health) {
        told = told || (h == DeviceHealth::PoorSignal && m.contains(QStringLiteral("I can't see your face")));
        lost = lost || (h == DeviceHealth::Lost && m.contains(QStringLiteral("I can't see your face")));
    }
    EXPECT_TRUE(told);
    EXPECT_TRUE(lost);
}

TEST(RecordedTraces, ABrokenRecordingIsRefusedWithFileAndLine) {
    quadrobot::testing::ensureApp();
    QTemporaryFile f;
    ASSERT_TRUE(f.open());
    f.write("{\"format\":\"quadrobot-device-stream\",\"v\":1,\"device\":\"MindWave\"}\n");
    f.close();
    QString error;
    auto p = FaceParams::fromMap(QVariantMap{{QStringLiteral("replay"), f.fileName()}}, &error);
    ASSERT_TRUE(p);
    FaceGestureHandler h(*p);
    h.start();
    EXPECT_EQ(h.health(), DeviceHealth::Unavailable);
    EXPECT_TRUE(h.healthMessage().contains(QStringLiteral(":1:1: this is a recording of a MindWave")))
        << h.healthMessage().toStdString();
}

TEST(RecordedTraces, AHeadTiltedToAShoulderGivesNoEyeCommand) {
    // lp_d9's recorded frames through the gesture logic, once as recorded and once with the
    // face tilted 20° in the picture (landmarks turned about the eyes' midpoint) from frame
    // 510 to 540, around the deliberate closure 521-533: upright it selects, tilted it does
    // not (eye readings of a tilted head are not trusted); the closures before and after
    // still select.
    QFile file(trace("lp_d9_from360.jsonl"));
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    std::vector<FaceFrame> frames;
    while (!file.atEnd()) {
        const QJsonObject line = QJsonDocument::fromJson(file.readLine()).object();
        if (!line.contains(QLatin1String("text")))
            continue;
        QString error;
        const auto f = FaceFrame::fromJson(line.value(QLatin1String("text")).toString().toUtf8(), &error);
        ASSERT_TRUE(f) << error.toStdString();
        frames.push_back(*f);
    }
    ASSERT_GT(frames.size(), 200u);
    const auto selects = [&](double tiltDeg) {
        GestureEngine engine;
        std::vector<qint64> at;
        const double a = tiltDeg * std::numbers::pi / 180;
        for (FaceFrame f : frames) {
            if (f.found && f.index >= 510 && f.index <= 540) {
                const ImagePoint l = f.landmarks[36], r = f.landmarks[45];
                const double cx = (l.x + r.x) / 2, cy = (l.y + r.y) / 2;
                for (ImagePoint &p : f.landmarks)
                    p = {cx + (p.x - cx) * std::cos(a) - (p.y - cy) * std::sin(a),
                         cy + (p.x - cx) * std::sin(a) + (p.y - cy) * std::cos(a)};
            }
            for (const auto &c : engine.process(f).commands)
                if (c.action == Action::SelectCurrent)
                    at.push_back(f.index);
        }
        return at;
    };
    const auto upright = selects(0);
    const auto inRange = [](const std::vector<qint64> &v, qint64 from, qint64 to) {
        return std::count_if(v.begin(), v.end(), [&](qint64 i) { return i >= from && i <= to; });
    };
    EXPECT_EQ(inRange(upright, 521, 545), 1);
    const auto tilted = selects(20);
    EXPECT_EQ(inRange(tilted, 510, 545), 0);
    EXPECT_EQ(inRange(tilted, 360, 509), inRange(upright, 360, 509));
    EXPECT_GE(inRange(tilted, 360, 509), 1);
    EXPECT_EQ(inRange(tilted, 546, 600), 1); // 554-566
}
