// SPDX-License-Identifier: GPL-3.0-or-later
// The Cyclops stereo RGB-D source against Middlebury 2014 ground truth, its folder layouts and
// timestamps, and the tabletop pipeline on a stereo cloud.
#include "quadrobot/vision/middlebury.h"
#include "quadrobot/vision/rgbd_source_factory.h"
#include "quadrobot/vision/stereo_rgbd_source.h"
#include "quadrobot/vision/tabletop_detector.h"

#include <opencv2/imgcodecs.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>

#include <unistd.h>

namespace fs = std::filesystem;
using namespace quadrobot::vision;

namespace {

const fs::path kTrainingQ = fs::path(QUADROBOT_SHARED_DATA_DIR) / "middlebury2014" / "trainingQ";

/// A temporary folder removed at the end of the test.
struct TempDir {
    fs::path path;
    explicit TempDir(const std::string &name)
        : path(fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()))) {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

/// One Cyclops frame of a Middlebury scene with the scene's ground truth, computed once per
/// scene for all tests (Cyclops takes 0.1-0.5 s a pair on the shared machine).
struct StereoCase {
    StereoScene scene;
    MiddleburyCalib calib;
    RgbdFrame frame;
    cv::Mat disparity; ///< what Cyclops returned, px (+inf = none)
};

const StereoCase &stereoCase(const std::string &name) {
    static std::map<std::string, StereoCase> cache;
    auto it = cache.find(name);
    if (it != cache.end())
        return it->second;
    StereoCase c;
    const fs::path dir = kTrainingQ / name;
    c.scene = loadStereoScene(dir);
    c.calib = readMiddleburyCalib(dir / "calib.txt");
    std::string error;
    RgbdSourceConfig config;
    config.type = RgbdSourceType::Stereo;
    config.path = dir;
    config.loop = false;
    auto source = openRgbdSource(config, &error);
    EXPECT_TRUE(source) << error;
    if (source) {
        auto frame = source->grab(&error);
        EXPECT_TRUE(frame) << error;
        if (frame)
            c.frame = std::move(*frame);
        c.disparity = dynamic_cast<StereoRgbdSource &>(*source).lastStereoFrame().disparity.clone();
    }
    return cache.emplace(name, std::move(c)).first->second;
}

/// Depth the ground-truth disparity means, m (calib.txt: Z = f·B / (d + doffs)).
double groundTruthDepth(const StereoCase &c, int u, int v) {
    const float d = c.scene.groundTruth.at<float>(v, u);
    if (!std::isfinite(d) || c.scene.mask.at<std::uint8_t>(v, u) != 255)
        return std::numeric_limits<double>::quiet_NaN();
    return c.calib.cam0(0, 0) * c.calib.baseline / 1000.0 / (double(d) + c.calib.doffs);
}

double percentile(std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, std::size_t(p * double(v.size())))];
}

} // namespace

// --- metric depth against the ground truth --------------------------------------------

class StereoDepthAccuracy : public ::testing::TestWithParam<std::string> {};

TEST_P(StereoDepthAccuracy, DepthMatchesTheGroundTruth) {
    const StereoCase &c = stereoCase(GetParam());
    ASSERT_EQ(c.frame.width, c.scene.left.cols);
    std::vector<double> relative;
    std::size_t known = 0;
    for (int v = 0; v < c.frame.height; ++v)
        for (int u = 0; u < c.frame.width; ++u) {
            const double zt = groundTruthDepth(c, u, v);
            if (!std::isfinite(zt))
                continue;
            ++known;
            const RgbdPoint &p = c.frame.points[std::size_t(v * c.frame.width + u)];
            if (p.isValid())
                relative.push_back(std::abs(double(p.z) - zt) / zt);
        }
    ASSERT_GT(known, 10000u);
    const double coverage = double(relative.size()) / double(known);
    const double median = percentile(relative, 0.5);
    const double within3 =
        double(std::count_if(relative.begin(), relative.end(), [](double e) { return e < 0.03; })) /
        double(relative.size());
    RecordProperty("coverage", std::to_string(coverage));
    RecordProperty("median_relative_depth_error", std::to_string(median));
    RecordProperty("share_within_3_percent", std::to_string(within3));
    std::printf("%s: depth for %.1f %% of the known pixels, median error %.2f %%, %.1f %% within "
                "3 %% (3 cm at 1 m)\n",
                GetParam().c_str(), 100 * coverage, 100 * median, 100 * within3);
    // A user reaching for or highlighting an object cares about centimetres at arm's length:
    // half the points within 1 % (1 cm at 1 m) and most within 3 %. Cyclops leaves some
    // pixels without depth (docs/stereo.md: 7-17 % invalid on these scenes), and its wrong
    // matches (5-15 % "bad" > 2 px) make the tail, hence the shares below 100 %.
    EXPECT_LT(median, 0.01);
    EXPECT_GT(within3, 0.80);
    EXPECT_GT(coverage, 0.70);
}

INSTANTIATE_TEST_SUITE_P(Middlebury, StereoDepthAccuracy,
                         ::testing::Values("Playtable", "Adirondack", "Piano"));

TEST(StereoRgbdSource, PointsReprojectThroughTheCalibration) {
    const StereoCase &c = stereoCase("Playtable");
    const double f = c.calib.cam0(0, 0);
    const double cx = c.calib.cam0(0, 2);
    const double cy = c.calib.cam0(1, 2);
    const double fb = f * c.calib.baseline / 1000.0;
    int checked = 0;
    for (int v = 0; v < c.frame.height; v += 7)
        for (int u = 0; u < c.frame.width; u += 7) {
            const RgbdPoint &p = c.frame.points[std::size_t(v * c.frame.width + u)];
            if (!p.isValid())
                continue;
            ++checked;
            // The point is the pixel's ray at the depth its own disparity gives.
            const double d = c.disparity.at<float>(v, u);
            const double z = p.z;
            ASSERT_NEAR(z, fb / (d + c.calib.doffs), 1e-4 * z);
            ASSERT_NEAR(double(p.x), (u - cx) * z / f, 1e-4);
            ASSERT_NEAR(double(p.y), (v - cy) * z / f, 1e-4);
        }
    EXPECT_GT(checked, 3000);
}

TEST(StereoRgbdSource, OrganisedWithTheLeftImagesColourAndNaNWithoutDisparity) {
    const StereoCase &c = stereoCase("Playtable");
    EXPECT_TRUE(c.frame.isOrganised());
    EXPECT_EQ(c.frame.width, 680); // calib.txt width x height of trainingQ/Playtable
    EXPECT_EQ(c.frame.height, 463);
    int invalid = 0;
    for (int v = 0; v < c.frame.height; ++v)
        for (int u = 0; u < c.frame.width; ++u) {
            const RgbdPoint &p = c.frame.points[std::size_t(v * c.frame.width + u)];
            const cv::Vec3b bgr = c.scene.left.at<cv::Vec3b>(v, u);
            ASSERT_EQ(p.r, bgr[2]);
            ASSERT_EQ(p.g, bgr[1]);
            ASSERT_EQ(p.b, bgr[0]);
            if (!std::isfinite(c.disparity.at<float>(v, u))) {
                ++invalid;
                ASSERT_TRUE(std::isnan(p.x) && std::isnan(p.y) && std::isnan(p.z))
                    << "pixel " << u << "," << v << " has no disparity but a point";
            } else {
                ASSERT_TRUE(p.isValid()) << "pixel " << u << "," << v; // all within 5 m here
            }
        }
    EXPECT_GT(invalid, 0); // Cyclops leaves occlusions and untextured walls empty
    EXPECT_EQ(c.frame.validCount(), c.frame.points.size() - std::size_t(invalid));
}

// --- folders and timestamps -----------------------------------------------------------

TEST(StereoFolderSource, StillSceneRepeatsWithIncreasingTimestamps) {
    std::string error;
    auto source = StereoFolderSource::open(kTrainingQ / "ArtL", true, {}, &error);
    ASSERT_TRUE(source) << error;
    double last = -1;
    for (int k = 0; k < 3; ++k) {
        auto pair = source->next(&error);
        ASSERT_TRUE(pair) << error;
        EXPECT_GT(pair->timestamp, last);
        EXPECT_EQ(pair->numDisparities, 64); // ArtL's calib.txt ndisp
        last = pair->timestamp;
    }
    auto once = StereoFolderSource::open(kTrainingQ / "ArtL", false, {}, &error);
    ASSERT_TRUE(once && once->next(&error));
    EXPECT_FALSE(once->next(&error));
    EXPECT_EQ(error, "end of sequence");
}

TEST(StereoFolderSource, RecordingTakesTimestampsFromTheFileNamesAndLoopsOn) {
    TempDir dir("stereo_recording");
    const fs::path scene = kTrainingQ / "ArtL";
    const std::vector<std::string> stamps = {"20121214T142255.100000", "20121214T142255.200000",
                                             "20121214T142255.300000"};
    for (const auto &s : stamps) {
        fs::copy_file(scene / "im0.png", dir.path / ("cam_left_" + s + ".png"));
        fs::copy_file(scene / "im1.png", dir.path / ("cam_right_" + s + ".png"));
    }
    fs::copy_file(scene / "calib.txt", dir.path / "calib.txt");
    std::string error;
    auto source = StereoFolderSource::open(dir.path, true, {}, &error);
    ASSERT_TRUE(source) << error;
    EXPECT_EQ(source->size(), 3u);
    std::vector<double> t;
    for (int k = 0; k < 5; ++k) {
        auto pair = source->next(&error);
        ASSERT_TRUE(pair) << error;
        t.push_back(pair->timestamp);
    }
    const double t0 = *timestampFromFileName(stamps[0]);
    EXPECT_NEAR(t[0], t0, 1e-5);
    EXPECT_NEAR(t[1] - t[0], 0.1, 1e-5); // the recording's own spacing
    EXPECT_NEAR(t[2] - t[1], 0.1, 1e-5);
    EXPECT_GT(t[3], t[2]); // the replay continues after the last pair
    EXPECT_NEAR(t[4] - t[3], 0.1, 1e-5);
}

TEST(StereoFolderSource, BadInputIsNamed) {
    std::string error;
    EXPECT_FALSE(StereoFolderSource::open("/nonexistent/pairs", false, {}, &error));
    EXPECT_NE(error.find("/nonexistent/pairs"), std::string::npos) << error;

    TempDir dir("stereo_bad");
    fs::copy_file(kTrainingQ / "ArtL" / "im0.png", dir.path / "left1.png");
    fs::copy_file(kTrainingQ / "ArtL" / "im1.png", dir.path / "right1.png");
    EXPECT_FALSE(StereoFolderSource::open(dir.path, false, {}, &error));
    EXPECT_NE(error.find("no calibration"), std::string::npos) << error;

    fs::copy_file(kTrainingQ / "ArtL" / "calib.txt", dir.path / "calib.txt");
    fs::copy_file(kTrainingQ / "ArtL" / "im0.png", dir.path / "left3.png"); // no right3.png
    EXPECT_FALSE(StereoFolderSource::open(dir.path, false, {}, &error));
    EXPECT_NE(error.find("left3.png: no matching right image"), std::string::npos) << error;

    fs::remove(dir.path / "left3.png");
    std::ofstream(dir.path / "left2.png") << "not a png";
    fs::copy_file(kTrainingQ / "ArtL" / "im1.png", dir.path / "right2.png");
    auto source = StereoFolderSource::open(dir.path, false, {}, &error);
    ASSERT_TRUE(source) << error;
    EXPECT_TRUE(source->next(&error)) << error;
    EXPECT_FALSE(source->next(&error)); // the broken file costs its own pair only
    EXPECT_NE(error.find("left2.png: not a readable image"), std::string::npos) << error;
    EXPECT_FALSE(source->next(&error));
    EXPECT_EQ(error, "end of sequence");
}

TEST(StereoCameraSource, MissingCalibrationOrDeviceIsNamed) {
    std::string error;
    EXPECT_FALSE(StereoCameraSource::open("/dev/video0", "/dev/video1", {}, &error));
    EXPECT_NE(error.find("no calibration file"), std::string::npos) << error;
    EXPECT_FALSE(StereoCameraSource::open("/dev/nonexistent-left", "/dev/nonexistent-right",
                                          kTrainingQ / "ArtL" / "calib.txt", &error));
    EXPECT_NE(error.find("/dev/nonexistent-left"), std::string::npos) << error;
}

TEST(StereoCameraSource, LiveCameraGivesOrganisedCloudsWithIncreasingTimestamps) {
    // A live pair needs two V4L2 cameras and their calibration, named by the environment.
    const char *left = std::getenv("QUADROBOT_STEREO_LEFT");
    const char *right = std::getenv("QUADROBOT_STEREO_RIGHT");
    const char *calibration = std::getenv("QUADROBOT_STEREO_CALIBRATION");
    if (!left || !right || !calibration)
        GTEST_SKIP() << "no stereo camera: set QUADROBOT_STEREO_LEFT, QUADROBOT_STEREO_RIGHT "
                        "(/dev/videoN) and QUADROBOT_STEREO_CALIBRATION (a .yml)";
    RgbdSourceConfig config;
    config.type = RgbdSourceType::Stereo;
    config.leftDevice = left;
    config.rightDevice = right;
    config.calibration = calibration;
    std::string error;
    auto source = openRgbdSource(config, &error);
    ASSERT_TRUE(source) << error;
    const StereoCalibration calib = readStereoCalibration(calibration);
    double last = -1;
    for (int k = 0; k < 3; ++k) {
        auto frame = source->grab(&error);
        ASSERT_TRUE(frame) << error;
        EXPECT_EQ(frame->width, calib.imageSize.width);
        EXPECT_EQ(frame->height, calib.imageSize.height);
        EXPECT_GT(frame->timestamp, last);
        last = frame->timestamp;
        EXPECT_GT(frame->validCount(), 0u);
    }
}

TEST(RgbdSourceFactory, StereoOptionsAreCheckedAndNamed) {
    RgbdSourceConfig c;
    c.type = RgbdSourceType::Stereo;
    c.path = kTrainingQ / "ArtL";
    c.cyclopsOptions = "levels=1:nosuchkey=3";
    std::string error;
    EXPECT_FALSE(openRgbdSource(c, &error));
    EXPECT_NE(error.find("nosuchkey"), std::string::npos) << error;
    c.path.clear();
    c.cyclopsOptions.clear();
    EXPECT_FALSE(openRgbdSource(c, &error));
    EXPECT_NE(error.find("folder of pairs or both camera devices"), std::string::npos) << error;
    EXPECT_EQ(parseRgbdSourceType("stereo"), RgbdSourceType::Stereo);
    EXPECT_EQ(parseRgbdSourceType("openni2"), RgbdSourceType::OpenNI2);
    EXPECT_FALSE(parseRgbdSourceType("kinect"));
}

// --- the pipeline on a stereo cloud ---------------------------------------------------

TEST(StereoPipeline, FindsTheFloorOfAStereoSceneWhereTheGroundTruthHasIt) {
    // Playtable: a children's table, chairs and a bucket on a carpet seen from ~2-3 m. The
    // white table top has no texture, so stereo gives it no depth; the carpet is the dominant
    // plane. One pixel of disparity is 3-8 cm of depth there, Cyclops' sub-pixel SGBM ~1/4 of
    // that, so the plane band and the lowest object height are 3 cm instead of the Kinect's
    // 1.5 / 1 cm (docs/objects.md, "Stereo source").
    const StereoCase &c = stereoCase("Playtable");
    TabletopDetector::Params params;
    params.planeDistance = 0.03F;
    params.minHeight = 0.03F;
    TabletopDetector detector(params);
    const DetectionResult r = detector.detect(c.frame);

    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_TRUE(r.table.found);
    const Eigen::Vector4f plane = r.table.coefficients;
    // The plane must be a real surface of the scene, not a stereo artefact: the ground-truth
    // points at its pixels lie on it, within the plane band.
    int known = 0;
    int onPlane = 0;
    const double f = c.calib.cam0(0, 0);
    for (int i : r.table.inliers) {
        const int u = i % c.frame.width;
        const int v = i / c.frame.width;
        const double z = groundTruthDepth(c, u, v);
        if (!std::isfinite(z))
            continue;
        const Eigen::Vector3f p(float((u - c.calib.cam0(0, 2)) * z / f),
                                float((v - c.calib.cam0(1, 2)) * z / f), float(z));
        ++known;
        onPlane += std::abs(plane.head<3>().dot(p) + plane[3]) < 0.03F ? 1 : 0;
    }
    std::printf("Playtable: table of %zu points, %d with ground truth, %.1f %% of those on the "
                "plane; %zu objects\n",
                r.table.inliers.size(), known, 100.0 * onPlane / std::max(1, known),
                r.objects.size());
    ASSERT_GT(known, 1000);
    EXPECT_GT(double(onPlane) / known, 0.9);
    // Standing on it, right of the table, the orange bucket: found above the floor where the
    // ground truth has it, though the noisier stereo surface cuts it into up to four pieces
    // (docs/objects.md).
    int orange = 0;
    for (const auto &o : r.objects) {
        const bool isOrange = o.colour[0] > 180 && o.colour[1] < 110 && o.colour[2] < 50;
        if (!isOrange)
            continue;
        ++orange;
        Eigen::Vector3d stereo(0, 0, 0), truth(0, 0, 0);
        int n = 0;
        for (int i : o.pointIndices) {
            const int u = i % c.frame.width;
            const int v = i / c.frame.width;
            const double z = groundTruthDepth(c, u, v);
            if (!std::isfinite(z))
                continue;
            const RgbdPoint &p = c.frame.points[std::size_t(i)];
            stereo += Eigen::Vector3d(p.x, p.y, p.z);
            truth += Eigen::Vector3d((u - c.calib.cam0(0, 2)) * z / f,
                                     (v - c.calib.cam0(1, 2)) * z / f, z);
            ++n;
        }
        ASSERT_GT(n, 100);
        // Where the patient's arm or the projector would go: within 5 cm of the truth at 1.9 m.
        EXPECT_LT((stereo - truth).norm() / n, 0.05)
            << "bucket piece at " << (truth / n).transpose();
        EXPECT_LT(o.size.z(), 0.35F); // a bucket's height, not a wall
    }
    EXPECT_GE(orange, 1);
}
