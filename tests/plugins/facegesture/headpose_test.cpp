// SPDX-License-Identifier: GPL-3.0-or-later
// HeadPoseEstimator (cv::solvePnP on the rigid landmarks) and the pose pointer source, on a
// synthetic face with known turns: a face of other proportions than the estimator's generic
// model (as a real person's is), turned about a neck axis behind it and projected by a
// pinhole webcam.
#include "headpointer.h"
#include "headpose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace quadrobot::facegesture;

namespace {

struct P3 {
    double x, y, z;
};

/// A face in eye distances (x right in the picture, y down, z away from the camera): a
/// longer, more prominent nose than the generic model's, eyes less deep-set.
P3 facePoint(int landmark) {
    switch (landmark) {
    case 36: return {-0.7, 0.02, 0.14};
    case 39: return {-0.27, 0.0, 0.0};
    case 42: return {0.27, 0.0, 0.0};
    case 45: return {0.7, 0.02, 0.14};
    case 27: return {0.0, -0.08, -0.1};
    case 28: return {0.0, 0.2, -0.3};
    case 29: return {0.0, 0.45, -0.45};
    case 30: return {0.0, 0.7, -0.65};
    case 31: return {-0.28, 0.8, -0.25};
    case 32: return {-0.14, 0.85, -0.35};
    case 33: return {0.0, 0.87, -0.42};
    case 34: return {0.14, 0.85, -0.35};
    case 35: return {0.28, 0.8, -0.25};
    default: return {0, 0.5, 0.3}; // not used by the estimator
    }
}

/// The face turned by \a yawDeg (+: nose to the picture's right) and \a pitchDeg (+: down)
/// about a neck axis 1.5 eye distances behind the eyes, shifted by \a shiftX eye distances,
/// 64 px between the eyes, 10 eye distances from a 640×480 camera with f = 640 px.
FaceFrame view(double yawDeg, double pitchDeg, double shiftX = 0) {
    const double yaw = yawDeg * std::numbers::pi / 180, pitch = pitchDeg * std::numbers::pi / 180;
    FaceFrame f;
    f.width = 640;
    f.height = 480;
    f.found = true;
    for (int i = 0; i < landmark::kCount; ++i) {
        P3 p = facePoint(i);
        p.z -= 1.5; // the neck axis at the origin
        // Pitch about x (nose down: the tip at -z goes to +y), then yaw about y (nose to +x).
        const double y1 = p.y * std::cos(pitch) - p.z * std::sin(pitch);
        const double z1 = p.y * std::sin(pitch) + p.z * std::cos(pitch);
        const double x2 = p.x * std::cos(yaw) - z1 * std::sin(yaw);
        const double z2 = p.x * std::sin(yaw) + z1 * std::cos(yaw);
        const double X = (x2 + shiftX) * 64, Y = y1 * 64, Z = (z2 + 1.5 + 10) * 64;
        f.landmarks[static_cast<std::size_t>(i)] = {320 + 640 * X / Z, 240 + 640 * Y / Z};
    }
    return f;
}

FaceMeasures measuresOf(HeadPoseEstimator &est, const FaceFrame &f) {
    FaceMeasures m;
    m.valid = true;
    m.eyeDistance = 64;
    m.noseX = f.landmarks[30].x;
    m.noseY = f.landmarks[30].y;
    if (const auto a = est.estimate(f)) {
        m.poseValid = true;
        m.facingX = a->facingX;
        m.facingY = a->facingY;
    }
    return m;
}

} // namespace

TEST(HeadPose, TurnsAndNodsAreMeasuredInDegrees) {
    HeadPoseEstimator est;
    const auto front = est.estimate(view(0, 0));
    ASSERT_TRUE(front);
    // A face of other proportions than the model (its nose 20 % longer): the angles come out
    // up to about a third too large or small — a gain, which the pointer's range absorbs —
    // but with the right sign, symmetric, and each axis free of the other.
    EXPECT_LT(std::abs(front->yawDeg), 3);
    EXPECT_LT(std::abs(front->rollDeg), 1);
    const auto right = est.estimate(view(15, 0));
    ASSERT_TRUE(right);
    EXPECT_NEAR(right->yawDeg - front->yawDeg, 15, 5);
    EXPECT_GT(right->facingX, front->facingX + 0.2);
    const auto left = est.estimate(view(-15, 0));
    ASSERT_TRUE(left);
    EXPECT_NEAR(left->yawDeg - front->yawDeg, -(right->yawDeg - front->yawDeg), 1);
    est.reset(); // a new face: no previous pose to start from
    const auto down = est.estimate(view(0, 10));
    ASSERT_TRUE(down);
    EXPECT_NEAR(down->pitchDeg - front->pitchDeg, 10, 3.5);
    EXPECT_NEAR(down->yawDeg - front->yawDeg, 0, 1);
}

TEST(HeadPose, NoFaceNoPose) {
    HeadPoseEstimator est;
    FaceFrame none;
    EXPECT_FALSE(est.estimate(none));
}

TEST(HeadPointer, PoseSourceFollowsTurnsButNotASidewaysLean) {
    HeadPointer::Params p;
    p.source = PointerSource::Pose;
    p.deadZonePx = 0;
    HeadPointer pose(p);
    p.source = PointerSource::Nose;
    HeadPointer nose(p);
    HeadPoseEstimator est;
    std::int64_t t = 0;
    const auto hold = [&](const FaceFrame &f) {
        for (int i = 0; i < 150; ++i, t += 33) {
            const FaceMeasures m = measuresOf(est, f);
            pose.update(m, t, false);
            nose.update(m, t, false);
        }
    };
    hold(view(0, 0));
    EXPECT_NEAR(pose.position().x(), 960, 2);
    // Leaning a third of an eye distance to the side, face still to the screen: the nose
    // pointer goes to the edge, the pose pointer moves a little (the generic model does not
    // fit this face exactly, so part of the shift reads as a turn).
    hold(view(0, 0, 0.33));
    EXPECT_LT(nose.position().x(), 1);
    EXPECT_LT(std::abs(pose.position().x() - 960), 0.15 * 960);
    // Turning to one's left (nose to the picture's right, unmirrored) moves it left.
    hold(view(8, 0, 0.33));
    EXPECT_LT(pose.position().x(), 960 - 300);
}
