// SPDX-License-Identifier: GPL-3.0-or-later
// The head pointer and the One Euro filter on synthetic nose tracks with known answers.
#include "headpointer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace quadrobot::facegesture;

namespace {

FaceMeasures nose(double x, double y, double eyes = 60) {
    FaceMeasures m;
    m.valid = true;
    m.eyeDistance = eyes;
    m.noseX = x;
    m.noseY = y;
    return m;
}

HeadPointer::Params params() {
    HeadPointer::Params p;
    p.deadZonePx = 0;
    return p;
}

/// Runs \a frames frames of a constant nose position and returns the last pointer position.
QPointF settle(HeadPointer &hp, double x, double y, std::int64_t *t, int frames = 150) {
    for (int i = 0; i < frames; ++i) {
        hp.update(nose(x, y), *t, false);
        *t += 33;
    }
    return hp.position();
}

/// Feeds \a f a ramp of \a perFrame units per 33 ms frame for \a frames frames and returns how
/// far its output trails the ramp at the end.
double rampLag(OneEuroFilter &f, double perFrame, int frames) {
    double out = 0, target = 0;
    for (int i = 0; i < frames; ++i) {
        target = i * perFrame;
        out = f.filter(target, i * 33);
    }
    return target - out;
}

} // namespace

TEST(OneEuroFilter, SettlesOnAConstantAndFollowsAStep) {
    OneEuroFilter f(1.0, 0.0);
    double v = 0;
    for (int i = 0; i < 10; ++i)
        v = f.filter(5.0, i * 33);
    EXPECT_DOUBLE_EQ(v, 5.0);
    for (int i = 10; i < 200; ++i)
        v = f.filter(10.0, i * 33);
    EXPECT_NEAR(v, 10.0, 0.01);
}

TEST(OneEuroFilter, NoiseAtRestShrinksAndBetaLetsFastMovesThrough) {
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0, 1);
    OneEuroFilter slow(0.5, 0.0);
    double sumIn = 0, sumOut = 0;
    for (int i = 0; i < 600; ++i) {
        const double x = noise(rng);
        const double y = slow.filter(x, i * 33);
        if (i > 60) {
            sumIn += x * x;
            sumOut += y * y;
        }
    }
    // A 0.5 Hz first-order low-pass at 30 frames/s passes about a fifth of white noise.
    EXPECT_LT(std::sqrt(sumOut / sumIn), 0.3);
    // A ramp of 1000 units/s: with beta the lag is much smaller than without.
    OneEuroFilter noBeta(0.5, 0.0), withBeta(0.5, 0.05);
    EXPECT_LT(rampLag(withBeta, 33.0, 30), rampLag(noBeta, 33.0, 30) / 2);
}

TEST(OneEuroFilter, SpeedFloorKeepsNoiseFromOpeningItButNotAMove) {
    // Landmark noise on the screen (sd 40 px per frame at 30 frames/s) looks like 1000+ px/s
    // of speed: without a floor, beta opens the filter on it and the pointer trembles.
    std::mt19937 rng(11);
    std::normal_distribution<double> noise(0, 40);
    OneEuroFilter plain(0.15, 0.001), floored(0.15, 0.001, 1.0, 2000);
    double sumPlain = 0, sumFloored = 0;
    for (int i = 0; i < 900; ++i) {
        const double x = noise(rng);
        const double a = plain.filter(x, i * 33), b = floored.filter(x, i * 33);
        if (i > 90) {
            sumPlain += a * a;
            sumFloored += b * b;
        }
    }
    EXPECT_LT(std::sqrt(sumFloored / 810), 0.75 * std::sqrt(sumPlain / 810));
    // A deliberate head move (4000 px/s across the screen) still opens it: after 0.25 s it
    // trails by less than half of what the same filter without beta does.
    OneEuroFilter move(0.15, 0.001, 1.0, 2000), noBeta(0.15, 0.0);
    EXPECT_LT(rampLag(move, 133.0, 8), rampLag(noBeta, 133.0, 8) / 2);
}

TEST(HeadPointer, StartsInTheMiddleAndTurningLeftMovesItLeft) {
    HeadPointer hp(params());
    hp.setWindow(QRectF(0, 0, 1920, 1080));
    std::int64_t t = 0;
    const QPointF centre = settle(hp, 320, 240, &t);
    EXPECT_NEAR(centre.x(), 960, 1);
    EXPECT_NEAR(centre.y(), 540, 1);
    // Unmirrored picture: the person turning to their left moves the nose to the right of
    // the picture; 0.1 eye distances of a 0.5 range is a fifth of the width.
    const QPointF left = settle(hp, 326, 240, &t);
    EXPECT_NEAR(left.x(), 960 - 1920 * 0.2, 2);
    EXPECT_NEAR(left.y(), 540, 1);
    // Down: the pointer goes down.
    const QPointF down = settle(hp, 320, 246, &t);
    EXPECT_GT(down.y(), 540 + 300);
}

TEST(HeadPointer, MirroredPictureSwapsTheDirection) {
    HeadPointer::Params p = params();
    p.mirrored = true;
    HeadPointer hp(p);
    std::int64_t t = 0;
    settle(hp, 320, 240, &t);
    EXPECT_GT(settle(hp, 326, 240, &t).x(), 960 + 300);
}

TEST(HeadPointer, StaysInsideTheWindowAndReachesItsCorners) {
    HeadPointer hp(params());
    hp.setWindow(QRectF(100, 50, 1920, 1080));
    std::int64_t t = 0;
    settle(hp, 320, 240, &t);
    // Half the range to the upper left of the person: the top-left corner, not beyond.
    const QPointF corner = settle(hp, 320 + 0.5 * 60, 240 - 0.5 * 60, &t);
    EXPECT_NEAR(corner.x(), 100, 1);
    EXPECT_NEAR(corner.y(), 50, 1);
    const QPointF other = settle(hp, 320 - 0.5 * 60, 240 + 0.5 * 60, &t);
    EXPECT_NEAR(other.x(), 100 + 1919, 1);
    EXPECT_NEAR(other.y(), 50 + 1079, 1);
}

TEST(HeadPointer, DeadZoneHoldsItStillUnderLandmarkNoise) {
    // The default smoothing and dead zone (16 px) on a still face.
    HeadPointer hp(HeadPointer::Params{});
    hp.setWindow(QRectF(0, 0, 1920, 1080));
    std::mt19937 rng(3);
    // 0.3 px of landmark noise (what the analyzer measures on a still face), which the
    // mapping magnifies to about 19 px on the screen before smoothing.
    std::normal_distribution<double> noise(0, 0.3);
    std::int64_t t = 0;
    settle(hp, 320, 240, &t, 60);
    int moves = 0;
    double sum2 = 0;
    for (int i = 0; i < 300; ++i, t += 33) {
        if (hp.update(nose(320 + noise(rng), 240 + noise(rng)), t, false))
            ++moves;
        const QPointF d = hp.position() - QPointF(960, 540);
        sum2 += d.x() * d.x() + d.y() * d.y();
    }
    EXPECT_LE(moves, 3);
    EXPECT_LE(std::sqrt(sum2 / 300), 2.0) << "issue 20: at most 2 px RMS at rest";
}

TEST(HeadPointer, FrozenAndPausedDoNotMoveIt) {
    HeadPointer hp(params());
    std::int64_t t = 0;
    const QPointF before = settle(hp, 320, 240, &t);
    for (int i = 0; i < 60; ++i, t += 33)
        EXPECT_FALSE(hp.update(nose(330, 240), t, true)); // a gesture is on its way
    EXPECT_EQ(hp.position(), before);
    hp.setPaused(true);
    for (int i = 0; i < 60; ++i, t += 33)
        EXPECT_FALSE(hp.update(nose(330, 240), t, false));
    hp.setPaused(false);
    EXPECT_LT(settle(hp, 330, 240, &t).x(), before.x() - 300);
}

TEST(HeadPointer, RecentreMakesTheCurrentHeadTheMiddle) {
    HeadPointer hp(params());
    std::int64_t t = 0;
    settle(hp, 320, 240, &t);
    EXPECT_LT(settle(hp, 330, 240, &t).x(), 700);
    hp.recentre();
    EXPECT_NEAR(settle(hp, 330, 240, &t).x(), 960, 2);
}

TEST(HeadPointer, LeaningCloserDoesNotChangeTheSpeed) {
    // The same head turn seen at twice the size (the face nearer the camera) moves the nose
    // twice as many pixels, and the pointer the same distance.
    HeadPointer near(params()), far(params());
    std::int64_t t1 = 0, t2 = 0;
    settle(near, 320, 240, &t1);
    settle(far, 320, 240, &t2);
    for (int i = 0; i < 150; ++i, t1 += 33, t2 += 33) {
        near.update(nose(332, 240, 120), t1, false);
        far.update(nose(326, 240, 60), t2, false);
    }
    EXPECT_NEAR(near.position().x(), far.position().x(), 2);
}

TEST(HeadPointer, AtTheEdgeItStaysStillUnderNoise) {
    // The head turned past the edge: the pointer sits at the edge and the other axis's
    // landmark noise does not shake it along the edge (the dead zone applies to the target
    // inside the window).
    HeadPointer hp(HeadPointer::Params{});
    hp.setWindow(QRectF(0, 0, 1920, 1080));
    std::int64_t t = 0;
    settle(hp, 320, 240, &t);
    settle(hp, 320 - 0.5 * 60, 240, &t); // a full range to the right: far past the edge
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0, 0.3);
    int moves = 0;
    for (int i = 0; i < 300; ++i, t += 33) {
        if (hp.update(nose(320 - 0.5 * 60 + noise(rng), 240 + noise(rng)), t, false))
            ++moves;
    }
    EXPECT_NEAR(hp.position().x(), 1919, 1);
    EXPECT_LE(moves, 3);
}

TEST(HeadPointer, TheNeutralIgnoresTheFirstFramesOfANewFace) {
    // Right after a face is found its landmarks settle for a few frames (50 px off on a still
    // photo): those frames must not become the screen's centre.
    HeadPointer hp(params());
    hp.setWindow(QRectF(0, 0, 1920, 1080));
    std::int64_t t = 0;
    for (int i = 0; i < 5; ++i, t += 33)
        hp.update(nose(370, 250), t, false);
    EXPECT_NEAR(settle(hp, 320, 240, &t).x(), 960, 2);
}

TEST(HeadPointer, ASmallFaceIsHeldAsStillAsALargeOne) {
    // A face 30 px between the eyes (far from the camera, or a 320×240 webcam) with 0.8 px
    // of landmark noise: each pixel of it is twice the screen distance it is on a 60 px face.
    // Without steadyEyesPx the pointer shakes (about 15 px RMS); with the default the dead
    // zone and speed floor grow for this face and it holds still. A deliberate turn still
    // reaches the edge.
    const auto jitter = [](double steadyEyes, double *reachX) {
        HeadPointer::Params p;
        p.steadyEyesPx = steadyEyes;
        HeadPointer hp(p);
        hp.setWindow(QRectF(0, 0, 1920, 1080));
        std::mt19937 rng(9);
        std::normal_distribution<double> noise(0, 0.8);
        std::int64_t t = 0;
        for (int i = 0; i < 60; ++i, t += 33)
            hp.update(nose(160, 120, 30), t, false);
        const QPointF rest = hp.position();
        double sum2 = 0;
        for (int i = 0; i < 300; ++i, t += 33) {
            hp.update(nose(160 + noise(rng), 120 + noise(rng), 30), t, false);
            const QPointF d = hp.position() - rest;
            sum2 += d.x() * d.x() + d.y() * d.y();
        }
        for (int i = 0; i < 90; ++i, t += 33)
            hp.update(nose(160 - 0.3 * 30 + noise(rng), 120 + noise(rng), 30), t, false);
        *reachX = hp.position().x();
        return std::sqrt(sum2 / 300);
    };
    double reach = 0;
    EXPECT_GT(jitter(0, &reach), 2.0) << "the noise this test needs";
    EXPECT_LE(jitter(HeadPointer::Params{}.steadyEyesPx, &reach), 2.0);
    EXPECT_NEAR(reach, 1919, 1);
}
