// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/tabletop_detector.h"

#include "synthetic_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

using namespace quadrobot::vision;
using quadrobot::vision::testing::SyntheticScene;

namespace {

const std::filesystem::path kPclData = std::filesystem::path(QUADROBOT_SHARED_DATA_DIR) / "pcl";

/// The detected object nearest to camera-frame point p.
const DetectedObject *nearest(const DetectionResult &r, const Eigen::Vector3f &p) {
    const DetectedObject *best = nullptr;
    float bestD = 1e9F;
    for (const auto &o : r.objects) {
        const float d = (o.position - p).norm();
        if (d < bestD) {
            bestD = d;
            best = &o;
        }
    }
    return best;
}

SyntheticScene threeShapes() {
    SyntheticScene s;
    s.cylinders.push_back({-0.25F, 0.05F, 0.04F, 0.12F}); // a can: r 4 cm, h 12 cm
    s.spheres.push_back({0.0F, -0.05F, 0.05F});             // a ball: r 5 cm
    s.boxes.push_back({0.25F, 0.05F, 0.10F, 0.06F, 0.15F, 30.0F}); // a carton
    return s;
}

} // namespace

TEST(TabletopDetector, FindsEachSyntheticShapeWithItsDimensions) {
    const SyntheticScene scene = threeShapes();
    TabletopDetector detector;
    const DetectionResult r = detector.detect(scene.render());
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_TRUE(r.table.found);
    // The table normal is the scene's up vector.
    EXPECT_GT(r.table.coefficients.head<3>().dot(scene.up()), 0.999F);
    ASSERT_EQ(r.objects.size(), 3U);
    ASSERT_EQ(r.clusters.size(), 3U);

    const auto *can = nearest(r, scene.toCamera(-0.25F, 0.05F, 0.06F));
    ASSERT_NE(can, nullptr);
    EXPECT_EQ(can->shape, ObjectShape::Cylinder);
    EXPECT_NEAR(can->radius, 0.04F, 0.004F);
    EXPECT_NEAR(can->size.z(), 0.12F, 0.01F);
    EXPECT_LT((can->position - scene.toCamera(-0.25F, 0.05F, 0.06F)).norm(), 0.01F);
    EXPECT_GT(std::abs(can->axis.dot(scene.up())), 0.98F);
    EXPECT_GT(can->colour[0], 150); // red can

    const auto *ball = nearest(r, scene.toCamera(0.0F, -0.05F, 0.05F));
    ASSERT_NE(ball, nullptr);
    EXPECT_EQ(ball->shape, ObjectShape::Sphere);
    EXPECT_NEAR(ball->radius, 0.05F, 0.004F);
    EXPECT_LT((ball->position - scene.toCamera(0.0F, -0.05F, 0.05F)).norm(), 0.01F);

    const auto *box = nearest(r, scene.toCamera(0.25F, 0.05F, 0.075F));
    ASSERT_NE(box, nullptr);
    EXPECT_EQ(box->shape, ObjectShape::Box);
    float foot[2] = {box->size.x(), box->size.y()};
    std::sort(foot, foot + 2);
    EXPECT_NEAR(foot[0], 0.06F, 0.01F);
    EXPECT_NEAR(foot[1], 0.10F, 0.01F);
    EXPECT_NEAR(box->size.z(), 0.15F, 0.01F);
    EXPECT_LT((box->position - scene.toCamera(0.25F, 0.05F, 0.075F)).norm(), 0.015F);
}

TEST(TabletopDetector, CountsManyObjectsExactly) {
    SyntheticScene s;
    for (int i = 0; i < 4; ++i)
        s.cylinders.push_back({-0.4F + 0.2F * float(i), 0.15F, 0.03F + 0.005F * float(i), 0.1F});
    for (int i = 0; i < 3; ++i)
        s.boxes.push_back({-0.3F + 0.25F * float(i), -0.15F, 0.08F, 0.08F, 0.05F, 15.0F * float(i)});
    TabletopDetector detector;
    const DetectionResult r = detector.detect(s.render(7));
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.objects.size(), 7U);
    int cylinders = 0;
    int boxes = 0;
    for (const auto &o : r.objects) {
        cylinders += o.shape == ObjectShape::Cylinder;
        boxes += o.shape == ObjectShape::Box;
    }
    EXPECT_EQ(cylinders, 4);
    EXPECT_EQ(boxes, 3);
}

/// Objects touching each other, as people leave them: two cartons side by side (the second
/// pushed back by 3 cm, so their fronts meet in a concave corner; with coplanar fronts the two
/// would be one L-shaped solid to any geometric test), a can against a carton, a can standing
/// on a carton.
SyntheticScene touchingObjects() {
    SyntheticScene s;
    s.boxes.push_back({-0.30F, 0.0F, 0.10F, 0.08F, 0.15F});
    s.boxes.push_back({-0.20F, 0.03F, 0.10F, 0.08F, 0.12F}); // touches the first one
    s.boxes.push_back({0.05F, 0.0F, 0.10F, 0.10F, 0.10F});
    s.cylinders.push_back({0.14F, -0.03F, 0.04F, 0.12F}); // touches that carton's side
    s.boxes.push_back({0.35F, 0.05F, 0.12F, 0.12F, 0.06F});
    s.cylinders.push_back({0.35F, 0.05F, 0.035F, 0.10F, 0.06F}); // stands on it
    return s;
}

TEST(TabletopDetector, SplitsTouchingAndStackedObjectsAtTheirConcaveCreases) {
    const SyntheticScene scene = touchingObjects();
    TabletopDetector detector;
    const DetectionResult r = detector.detect(scene.render(11));
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.objects.size(), 6U);
    // The stacked can is a cylinder of its own size, standing on the carton.
    const auto *can = nearest(r, scene.toCamera(0.35F, 0.05F, 0.11F));
    ASSERT_NE(can, nullptr);
    EXPECT_EQ(can->shape, ObjectShape::Cylinder);
    EXPECT_NEAR(can->radius, 0.035F, 0.005F);
    const auto *side = nearest(r, scene.toCamera(0.14F, -0.03F, 0.06F));
    ASSERT_NE(side, nullptr);
    EXPECT_EQ(side->shape, ObjectShape::Cylinder);
    EXPECT_NEAR(side->radius, 0.04F, 0.005F);
    // The two cartons face to face come back with their own heights.
    const auto *tall = nearest(r, scene.toCamera(-0.30F, 0.0F, 0.075F));
    const auto *low = nearest(r, scene.toCamera(-0.20F, 0.03F, 0.06F));
    ASSERT_NE(tall, nullptr);
    ASSERT_NE(low, nullptr);
    ASSERT_NE(tall, low);
    EXPECT_NEAR(tall->size.z(), 0.15F, 0.01F);
    EXPECT_NEAR(low->size.z(), 0.12F, 0.01F);
}

TEST(TabletopDetector, WithoutTheCreaseBarrierTouchingObjectsMerge) {
    TabletopDetector::Params p;
    p.concaveAngleDeg = 0.0F; // plain Euclidean clustering
    TabletopDetector detector(p);
    const DetectionResult r = detector.detect(touchingObjects().render(11));
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.objects.size(), 3U); // each touching pair is one cluster
}

TEST(TabletopDetector, UnorganisedCloudUsesRansacAndFindsTheSameObjects) {
    RgbdFrame frame = threeShapes().render(3);
    // Drop the image layout and the invalid points, as a fused background would.
    frame.points.erase(std::remove_if(frame.points.begin(), frame.points.end(),
                                      [](const RgbdPoint &p) { return !p.isValid(); }),
                       frame.points.end());
    frame.width = int(frame.points.size());
    frame.height = 1;
    TabletopDetector detector;
    const DetectionResult r = detector.detect(frame);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.objects.size(), 3U);
}

TEST(TabletopDetector, EmptyCloudIsReportedNotCrashed) {
    TabletopDetector detector;
    RgbdFrame empty;
    empty.origin = "empty.pcd";
    const DetectionResult r = detector.detect(empty);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("empty.pcd"), std::string::npos);
    EXPECT_NE(r.error.find("empty cloud"), std::string::npos);
    EXPECT_TRUE(r.objects.empty());
}

TEST(TabletopDetector, AllNaNFrameIsReported) {
    SyntheticScene s;
    RgbdFrame frame = s.render();
    for (auto &p : frame.points)
        p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
    TabletopDetector detector;
    const DetectionResult r = detector.detect(frame);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("NaN"), std::string::npos);
}

TEST(TabletopDetector, NoTableInViewIsReported) {
    // Only a ball hanging in front of the camera: no plane big enough to be a table.
    SyntheticScene s;
    s.tableHalfA = 0.0F;
    s.tableHalfB = 0.0F;
    s.spheres.push_back({0.0F, 0.0F, 0.08F});
    TabletopDetector detector;
    const DetectionResult r = detector.detect(s.render());
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("no table"), std::string::npos) << r.error;
}

TEST(TabletopDetector, EmptyTableGivesNoObjects) {
    TabletopDetector detector;
    const DetectionResult r = detector.detect(SyntheticScene{}.render());
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(r.objects.empty());
    EXPECT_GT(r.table.inliers.size(), 100000U);
}

// ---------------------------------------------------------------- real PCL / OSD scenes

/// Scores clusters against the mOSD labels as object_eval does: a segment is found when one
/// cluster holds at least half of it and it is at least half of that cluster.
struct OsdScore {
    int labelled = 0;
    int found = 0;
    int clusters = 0;
    int spurious = 0; ///< clusters mostly table / unlabelled, or with no majority segment
};

OsdScore scoreOsd(const RgbdFrame &frame, const DetectionResult &r) {
    OsdScore s;
    std::map<std::uint32_t, int> segment;
    for (const auto &p : frame.points)
        if (p.label >= 20)
            ++segment[p.label];
    s.labelled = int(segment.size());
    s.clusters = int(r.clusters.size());
    std::map<std::uint32_t, int> ownClusters;
    for (const auto &c : r.clusters) {
        std::map<std::uint32_t, int> votes;
        for (int i : c)
            ++votes[frame.points[std::size_t(i)].label];
        const auto top = std::max_element(votes.begin(), votes.end(),
                                          [](auto &a, auto &b) { return a.second < b.second; });
        if (top->first < 20 || 2 * top->second < int(c.size()))
            ++s.spurious;
        else if (2 * top->second >= segment[top->first])
            ++ownClusters[top->first];
    }
    for (const auto &[label, n] : ownClusters)
        s.found += n >= 1 ? 1 : 0;
    return s;
}

// test36 (three cylinders standing apart) and test31 (three cylinders, two of them touching):
// each object is its own cluster, touching or not, and no cluster is table.
TEST(TabletopDetectorReal, OsdCylinderScenesGiveOneClusterPerObjectTouchingOrNot) {
    for (const char *scene : {"test36.pcd", "test31.pcd"}) {
        SCOPED_TRACE(scene);
        std::string error;
        const auto frame = loadPcd(kPclData / "osd" / scene, &error);
        ASSERT_TRUE(frame) << error;
        ASSERT_TRUE(frame->hasLabels);
        TabletopDetector detector;
        const DetectionResult r = detector.detect(*frame);
        ASSERT_TRUE(r.ok) << r.error;
        const OsdScore s = scoreOsd(*frame, r);
        EXPECT_EQ(s.labelled, 3);
        EXPECT_EQ(s.clusters, 3);
        EXPECT_EQ(s.found, 3);
        EXPECT_EQ(s.spurious, 0);
    }
}

// The targets on every labelled OSD scene we have: >= 90 % of the objects found as
// their own cluster, <= 5 % spurious clusters (docs/objects.md has the per-scene table).
TEST(TabletopDetectorReal, OsdScenesMeetTheSegmentationTargets) {
    OsdScore all;
    TabletopDetector detector;
    std::vector<std::filesystem::path> files;
    for (const auto &e : std::filesystem::directory_iterator(kPclData / "osd"))
        if (e.path().extension() == ".pcd")
            files.push_back(e.path());
    ASSERT_EQ(files.size(), 14U);
    for (const auto &f : files) {
        std::string error;
        const auto frame = loadPcd(f, &error);
        ASSERT_TRUE(frame) << error;
        const DetectionResult r = detector.detect(*frame);
        ASSERT_TRUE(r.ok) << f << ": " << r.error;
        const OsdScore s = scoreOsd(*frame, r);
        all.labelled += s.labelled;
        all.found += s.found;
        all.clusters += s.clusters;
        all.spurious += s.spurious;
    }
    EXPECT_EQ(all.labelled, 78);
    EXPECT_GE(100.0 * all.found / all.labelled, 90.0) << all.found << " of " << all.labelled;
    EXPECT_LE(100.0 * all.spurious / all.clusters, 5.0) << all.spurious << " of " << all.clusters;
}

TEST(TabletopDetectorReal, MilkSceneHasItsObjects) {
    std::string error;
    const auto frame = loadPcd(kPclData / "milk_cartoon_all_small_clorox.pcd", &error);
    ASSERT_TRUE(frame) << error;
    TabletopDetector detector;
    const DetectionResult r = detector.detect(*frame);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_GE(r.objects.size(), 2U);
    for (const auto &o : r.objects) {
        EXPECT_GT(o.size.z(), 0.02F); // every object stands above the table
        EXPECT_LT(o.size.z(), 0.5F);
    }
}

// The classification target: the milk carton of milk_cartoon_all_small_clorox.pcd
// recognised with the milk model (PCL's correspondence-grouping tutorial data), with every
// shipped model loaded, and no other cluster (Clorox and detergent bottles, far objects)
// called a model.
TEST(TabletopDetectorReal, RecognisesTheMilkCartonAmongTheShippedModels) {
    std::string error;
    const auto frame = loadPcd(kPclData / "milk_cartoon_all_small_clorox.pcd", &error);
    ASSERT_TRUE(frame) << error;
    TabletopDetector detector;
    const std::filesystem::path models = std::filesystem::path(QUADROBOT_SOURCE_DIR) / "config" /
                                         "models";
    for (const char *name : {"milk_carton.pcd", "soup_can.pcd", "coffee_can.pcd",
                             "mustard_bottle.pcd", "cracker_box.pcd", "mug.pcd"}) {
        const auto model = loadObjectModel(models / name, &error);
        ASSERT_TRUE(model) << error;
        EXPECT_TRUE(detector.addModel(*model)) << name;
    }
    ASSERT_EQ(detector.modelCount(), 6U);
    const DetectionResult r = detector.detect(*frame);
    ASSERT_TRUE(r.ok) << r.error;
    std::vector<const DetectedObject *> recognised;
    for (const auto &o : r.objects)
        if (o.shape == ObjectShape::Model)
            recognised.push_back(&o);
    ASSERT_EQ(recognised.size(), 1U);
    const DetectedObject &milk = *recognised.front();
    EXPECT_EQ(milk.className, "milk_carton");
    EXPECT_GT(milk.modelScore, 0.6F);
    // The posed model's centre lies within half the carton's depth (5 cm) of the visible
    // surface's centroid, i.e. the pose puts the model onto the carton.
    Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
    for (int i : milk.pointIndices) {
        const RgbdPoint &p = frame->points[std::size_t(i)];
        centroid += Eigen::Vector3f(p.x, p.y, p.z);
    }
    centroid /= float(milk.pointIndices.size());
    EXPECT_LT((milk.position - centroid).norm(), 0.05F);
    EXPECT_GT(milk.pointIndices.size(), 5000U);
    EXPECT_GT(r.timings.classify, 0.0);

    // The same frame again: every cluster keeps its answer without new descriptors.
    const DetectionResult again = detector.detect(*frame);
    ASSERT_TRUE(again.ok);
    int models2 = 0;
    for (const auto &o : again.objects)
        models2 += o.shape == ObjectShape::Model && o.className == "milk_carton" ? 1 : 0;
    EXPECT_EQ(models2, 1);
    EXPECT_LT(again.timings.classify, 0.5 * r.timings.classify);
}

TEST(ObjectModel, MissingModelFileIsReported) {
    std::string error;
    EXPECT_FALSE(loadObjectModel("/nonexistent/milk.pcd", &error));
    EXPECT_NE(error.find("/nonexistent/milk.pcd"), std::string::npos);
    const auto milk = loadObjectModel(kPclData / "milk.pcd", &error);
    ASSERT_TRUE(milk) << error;
    EXPECT_EQ(milk->name, "milk");
    EXPECT_EQ(milk->points.size(), 13704U);
}
