// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/object_tracker.h"
#include "quadrobot/vision/tabletop_detector.h"

#include "synthetic_scene.h"

#include <gtest/gtest.h>

using namespace quadrobot::vision;
using quadrobot::vision::testing::SyntheticScene;

namespace {
DetectedObject object(ObjectShape shape, float x, float y, float z, float size) {
    DetectedObject o;
    o.shape = shape;
    o.position = {x, y, z};
    o.size = {size, size, size};
    return o;
}
int idNear(const std::vector<DetectedObject> &list, const Eigen::Vector3f &p) {
    for (const auto &o : list)
        if ((o.position - p).norm() < 0.02F)
            return o.id;
    return -1;
}
} // namespace

TEST(ObjectTracker, IdsStayWhileObjectsJitter) {
    ObjectTracker tracker;
    std::vector<DetectedObject> f1{object(ObjectShape::Cylinder, 0, 0, 1, 0.08F),
                                   object(ObjectShape::Box, 0.3F, 0, 1, 0.1F)};
    auto out1 = tracker.update(f1);
    ASSERT_EQ(out1.size(), 2U);
    // Next frame: order swapped, positions jitter by a few mm.
    std::vector<DetectedObject> f2{object(ObjectShape::Box, 0.303F, 0.002F, 1, 0.1F),
                                   object(ObjectShape::Cylinder, -0.002F, 0, 1.004F, 0.08F)};
    tracker.update(f2);
    EXPECT_EQ(f2[0].id, f1[1].id);
    EXPECT_EQ(f2[1].id, f1[0].id);
}

TEST(ObjectTracker, BrieflyMissedObjectKeepsItsPlaceThenGoes) {
    ObjectTracker tracker; // maxMissedFrames 3
    std::vector<DetectedObject> f{object(ObjectShape::Sphere, 0, 0, 1, 0.1F)};
    tracker.update(f);
    const int id = f[0].id;
    for (int i = 0; i < 3; ++i) {
        std::vector<DetectedObject> none;
        const auto out = tracker.update(none);
        ASSERT_EQ(out.size(), 1U) << "missed frame " << i;
        EXPECT_EQ(out[0].id, id);
    }
    std::vector<DetectedObject> none;
    EXPECT_TRUE(tracker.update(none).empty());
}

TEST(ObjectTracker, FastMovedObjectKeepsIdButNewObjectGetsNewOne) {
    ObjectTracker tracker;
    std::vector<DetectedObject> f1{object(ObjectShape::Cylinder, 0, 0, 1, 0.08F)};
    tracker.update(f1);
    // Slid 20 cm in one frame (beyond the 6 cm gate), same shape and size: same object.
    std::vector<DetectedObject> f2{object(ObjectShape::Cylinder, 0.2F, 0, 1, 0.08F)};
    tracker.update(f2);
    EXPECT_EQ(f2[0].id, f1[0].id);
    // A differently sized box appears where the can was: a new object.
    std::vector<DetectedObject> f3{object(ObjectShape::Cylinder, 0.2F, 0, 1, 0.08F),
                                   object(ObjectShape::Box, 0.0F, 0, 1, 0.2F)};
    tracker.update(f3);
    EXPECT_EQ(f3[0].id, f1[0].id);
    EXPECT_NE(f3[1].id, f1[0].id);
}

// The whole chain on rendered frames: a can slides 3 cm per frame past a static box and a
// ball; every object keeps its id in every frame.
TEST(ObjectTracker, MovedObjectKeepsItsIdThroughThePipeline) {
    TabletopDetector detector;
    ObjectTracker tracker;
    int canId = -1, boxId = -1, ballId = -1;
    for (int frame = 0; frame < 8; ++frame) {
        SyntheticScene s;
        const float canA = -0.35F + 0.03F * float(frame);
        s.cylinders.push_back({canA, 0.1F, 0.04F, 0.12F});
        s.boxes.push_back({0.3F, 0.1F, 0.08F, 0.08F, 0.1F, 10.0F});
        s.spheres.push_back({0.0F, -0.2F, 0.05F});
        auto r = detector.detect(s.render(unsigned(frame) + 1));
        ASSERT_TRUE(r.ok) << r.error;
        ASSERT_EQ(r.objects.size(), 3U) << "frame " << frame;
        const auto list = tracker.update(r.objects);
        ASSERT_EQ(list.size(), 3U);
        const int can = idNear(list, s.toCamera(canA, 0.1F, 0.06F));
        const int box = idNear(list, s.toCamera(0.3F, 0.1F, 0.05F));
        const int ball = idNear(list, s.toCamera(0.0F, -0.2F, 0.05F));
        ASSERT_GT(can, 0) << "frame " << frame;
        ASSERT_GT(box, 0);
        ASSERT_GT(ball, 0);
        if (frame == 0) {
            canId = can;
            boxId = box;
            ballId = ball;
        }
        EXPECT_EQ(can, canId) << "frame " << frame;
        EXPECT_EQ(box, boxId);
        EXPECT_EQ(ball, ballId);
    }
    EXPECT_EQ(tracker.nextId(), 4); // no id was ever handed out twice
}
