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

// test36 (three cylinders standing apart) and test31 (three cylinders, two of them touching):
// every cluster is mostly one labelled object, no cluster is table; apart objects are found
// each as their own cluster. Touching objects come back as one cluster (thesis 4.1.2 stage 3
// says so; docs/objects.md lists it as the main loss on the OSD scenes).
TEST(TabletopDetectorReal, OsdCylinderScenesGiveOneClusterPerStandaloneObject) {
    for (const char *scene : {"test36.pcd", "test31.pcd"}) {
        SCOPED_TRACE(scene);
        std::string error;
        const auto frame = loadPcd(kPclData / "osd" / scene, &error);
        ASSERT_TRUE(frame) << error;
        ASSERT_TRUE(frame->hasLabels);
        std::map<std::uint32_t, int> labelled; // object segment label -> points
        for (const auto &p : frame->points)
            if (p.label >= 20)
                ++labelled[p.label];
        TabletopDetector detector;
        const DetectionResult r = detector.detect(*frame);
        ASSERT_TRUE(r.ok) << r.error;
        std::map<std::uint32_t, int> ownClusters;
        for (const auto &c : r.clusters) {
            std::map<std::uint32_t, int> votes;
            for (int i : c)
                ++votes[frame->points[std::size_t(i)].label];
            const auto top = std::max_element(votes.begin(), votes.end(), [](auto &a, auto &b) {
                return a.second < b.second;
            });
            EXPECT_GE(top->first, 20U) << "a cluster of table or background";
            // Found as its own cluster: the cluster is mostly this object and holds most of it.
            if (2 * top->second >= int(c.size()) && 2 * top->second >= labelled[top->first])
                ++ownClusters[top->first];
        }
        if (std::string(scene) == "test36.pcd") {
            EXPECT_EQ(r.clusters.size(), 3U);
            for (const auto &[label, points] : labelled)
                EXPECT_EQ(ownClusters[label], 1) << "object " << label << " (" << points << ")";
        } else {
            EXPECT_EQ(r.clusters.size(), 2U); // the two touching cans are one cluster
            EXPECT_EQ(ownClusters.size(), 2U);
        }
    }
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

TEST(ObjectModel, MissingModelFileIsReported) {
    std::string error;
    EXPECT_FALSE(loadObjectModel("/nonexistent/milk.pcd", &error));
    EXPECT_NE(error.find("/nonexistent/milk.pcd"), std::string::npos);
    const auto milk = loadObjectModel(kPclData / "milk.pcd", &error);
    ASSERT_TRUE(milk) << error;
    EXPECT_EQ(milk->name, "milk");
    EXPECT_EQ(milk->points.size(), 13704U);
}
