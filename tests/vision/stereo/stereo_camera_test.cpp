// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/stereo_camera.h"

#include "quadrobot/vision/stereo_algorithm.h"
#include "quadrobot/vision/stereo_metrics.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

using namespace quadrobot::vision;
namespace fs = std::filesystem;

namespace {

const fs::path kSamples = fs::path(QUADROBOT_SHARED_DATA_DIR) / "opencv-samples";
constexpr double kSquare = 0.025; // metres, left_intrinsics.yml "square_size"
const cv::Size kPattern(9, 6);    // inner corners, the OpenCV sample's board

MiddleburyCalib syntheticCalib() {
    MiddleburyCalib m;
    m.cam0 = cv::Matx33d(500, 0, 160, 0, 500, 100, 0, 0, 1);
    m.cam1 = cv::Matx33d(500, 0, 170, 0, 500, 100, 0, 0, 1); // doffs = 10 px
    m.doffs = 10;
    m.baseline = 100; // mm
    m.width = 320;
    m.height = 200;
    return m;
}

// Loads the 13 chessboard pairs and calibrates once for all tests of the suite.
class ChessboardStereo : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        const auto list = readStereoImageList(kSamples / "stereo_calib.xml");
        std::vector<cv::Mat> lefts, rights;
        for (const auto &[l, r] : list) {
            lefts.push_back(cv::imread(l.string(), cv::IMREAD_GRAYSCALE));
            rights.push_back(cv::imread(r.string(), cv::IMREAD_GRAYSCALE));
        }
        s_pairs = static_cast<int>(list.size());
        s_result = new ChessboardCalibrationResult(
            calibrateStereoFromChessboards(lefts, rights, kPattern, kSquare));
        s_lefts = new std::vector<cv::Mat>(lefts);
        s_rights = new std::vector<cv::Mat>(rights);
    }
    static void TearDownTestSuite() {
        delete s_result;
        delete s_lefts;
        delete s_rights;
    }
    static inline ChessboardCalibrationResult *s_result = nullptr;
    static inline std::vector<cv::Mat> *s_lefts = nullptr;
    static inline std::vector<cv::Mat> *s_rights = nullptr;
    static inline int s_pairs = 0;
};

} // namespace

// Known geometry: with f = 500 px, B = 0.1 m and doffs = 10 px, d = 15 px means
// Z = f * B / (d + doffs) = 2 m exactly, and X = (x - cx) * Z / f.
TEST(StereoDepth, ReprojectsDisparityWithFTimesBOverD) {
    const StereoRectifier rectifier(calibrationFromMiddlebury(syntheticCalib()));
    EXPECT_DOUBLE_EQ(rectifier.focalLength(), 500.0);
    EXPECT_DOUBLE_EQ(rectifier.baseline(), 0.1);
    cv::Mat d(200, 320, CV_32F, cv::Scalar(15.0f));
    d.at<float>(0, 0) = kInvalidDisparity;
    cv::Mat bgr(200, 320, CV_8UC3, cv::Scalar(1, 2, 3));
    const PointCloudXYZRGB cloud = disparityToPointCloud(d, bgr, rectifier.Q());
    ASSERT_EQ(cloud.xyz.size(), d.size());
    const cv::Vec3f p = cloud.xyz.at<cv::Vec3f>(150, 260);
    EXPECT_NEAR(p[2], 2.0f, 1e-6f);
    EXPECT_NEAR(p[0], (260 - 160) * 2.0f / 500.0f, 1e-6f);
    EXPECT_NEAR(p[1], (150 - 100) * 2.0f / 500.0f, 1e-6f);
    EXPECT_TRUE(std::isnan(cloud.xyz.at<cv::Vec3f>(0, 0)[2]));
    EXPECT_EQ(cloud.validCount(), 320 * 200 - 1);
    EXPECT_EQ(cloud.bgr.at<cv::Vec3b>(150, 260), cv::Vec3b(1, 2, 3));
}

class StereoDepthPlanes : public ::testing::TestWithParam<float> {};

TEST_P(StereoDepthPlanes, DepthIsInverseInDisparityAndFarPointsAreDropped) {
    const StereoRectifier rectifier(calibrationFromMiddlebury(syntheticCalib()));
    const float disparity = GetParam();
    cv::Mat d(4, 4, CV_32F, cv::Scalar(disparity));
    const auto cloud =
        disparityToPointCloud(d, cv::Mat(4, 4, CV_8UC3, cv::Scalar::all(0)), rectifier.Q(), 4.0f);
    const double z = 500.0 * 0.1 / (static_cast<double>(disparity) + 10.0);
    const float got = cloud.xyz.at<cv::Vec3f>(2, 2)[2];
    if (z > 4.0)
        EXPECT_TRUE(std::isnan(got));
    else
        EXPECT_NEAR(got, z, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Disparities, StereoDepthPlanes,
                         ::testing::Values(0.0f, 2.5f, 10.0f, 40.0f, 90.0f, -10.0f));

TEST(StereoDepth, MiddleburyGroundTruthGivesCalibDepth) {
    const StereoScene scene = loadStereoScene(fs::path(QUADROBOT_SHARED_DATA_DIR) /
                                              "middlebury2014/trainingQ/Motorcycle");
    const StereoRectifier rectifier(calibrationFromMiddlebury(*scene.calib));
    const auto cloud = disparityToPointCloud(scene.groundTruth, scene.left, rectifier.Q());
    const float gt = scene.groundTruth.at<float>(200, 300);
    ASSERT_TRUE(std::isfinite(gt));
    const double z = scene.calib->baseline / 1000.0 * scene.calib->cam0(0, 0) /
                     (static_cast<double>(gt) + scene.calib->doffs);
    EXPECT_NEAR(cloud.xyz.at<cv::Vec3f>(200, 300)[2], z, 1e-5 * z);
}

TEST(StereoCalibrationFile, RoundTripsAndNamesBadFiles) {
    const fs::path file = fs::temp_directory_path() / "quadrobot_stereo_calib_test.yml";
    StereoCalibration c = calibrationFromMiddlebury(syntheticCalib());
    c.rmsError = 0.25;
    writeStereoCalibration(file, c);
    const StereoCalibration back = readStereoCalibration(file);
    EXPECT_EQ(back.imageSize, c.imageSize);
    EXPECT_EQ(cv::norm(back.cameraMatrix2, c.cameraMatrix2), 0.0);
    EXPECT_EQ(cv::norm(back.T, c.T), 0.0);
    EXPECT_DOUBLE_EQ(back.rmsError, 0.25);
    std::ofstream(file) << "%YAML:1.0\n---\nimage_width: 10\nimage_height: 10\n";
    try {
        readStereoCalibration(file);
        FAIL();
    } catch (const std::runtime_error &e) {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("M1"), std::string::npos) << e.what();
    }
    fs::remove(file);
    EXPECT_THROW(readStereoCalibration(file), std::runtime_error);
}

TEST_F(ChessboardStereo, CalibratesWithSubPixelReprojectionError) {
    EXPECT_EQ(s_pairs, 13);
    EXPECT_GE(s_result->usedPairs.size(), 10u);
    EXPECT_LT(s_result->calibration.rmsError, 1.0);
    // The sample's own single-camera calibration of the left camera (left_intrinsics.yml)
    // found f = 535.9 px; the stereo calibration must agree within a few percent.
    EXPECT_NEAR(s_result->calibration.cameraMatrix1.at<double>(0, 0), 535.9, 30.0);
}

TEST_F(ChessboardStereo, RectifiedCornersShareRows) {
    // Epipolar error after rectification: |y_left - y_right| of each corner pair.
    const StereoRectifier rectifier(s_result->calibration);
    std::vector<double> errors;
    for (std::size_t k = 0; k < s_result->leftCorners.size(); ++k) {
        const auto l = rectifier.rectifyLeftPoints(s_result->leftCorners[k]);
        const auto r = rectifier.rectifyRightPoints(s_result->rightCorners[k]);
        for (std::size_t i = 0; i < l.size(); ++i)
            errors.push_back(std::abs(static_cast<double>(l[i].y - r[i].y)));
    }
    std::sort(errors.begin(), errors.end());
    double mean = 0.0;
    for (double e : errors)
        mean += e / static_cast<double>(errors.size());
    RecordProperty("mean_epipolar_error_px", std::to_string(mean));
    // Measured: mean 0.21 px, a few corners up to 4 px (a tail, hence the 95th percentile).
    EXPECT_LT(mean, 0.4);
    EXPECT_LT(errors[errors.size() * 95 / 100], 1.0);
    // Regression guard on this set's measured baseline (0.0836 m); the independent check of
    // the metric scale is TriangulatedBoardHasTheTrueSquareSize.
    EXPECT_NEAR(rectifier.baseline(), 0.0836, 0.005);
}

TEST_F(ChessboardStereo, TriangulatedBoardHasTheTrueSquareSize) {
    const StereoRectifier rectifier(s_result->calibration);
    const cv::Matx44d q(rectifier.Q());
    double sum = 0.0;
    int n = 0;
    for (std::size_t k = 0; k < s_result->leftCorners.size(); ++k) {
        const auto l = rectifier.rectifyLeftPoints(s_result->leftCorners[k]);
        const auto r = rectifier.rectifyRightPoints(s_result->rightCorners[k]);
        std::vector<cv::Vec3d> p;
        for (std::size_t i = 0; i < l.size(); ++i) {
            const cv::Vec4d h = q * cv::Vec4d(l[i].x, l[i].y, l[i].x - r[i].x, 1.0);
            p.emplace_back(h[0] / h[3], h[1] / h[3], h[2] / h[3]);
        }
        for (int y = 0; y < kPattern.height; ++y)
            for (int x = 0; x + 1 < kPattern.width; ++x) {
                sum += cv::norm(p[static_cast<std::size_t>(y * kPattern.width + x)] -
                                p[static_cast<std::size_t>(y * kPattern.width + x + 1)]);
                ++n;
            }
    }
    EXPECT_NEAR(sum / n, kSquare, 0.02 * kSquare); // within 2%
}

TEST_F(ChessboardStereo, DepthSourceGivesAnOrganisedCloudAtTheBoardsDistance) {
    StereoDepthParams params;
    params.cyclops = tunedCyclopsParams();
    params.cyclops.numDisparities = 160;
    StereoDepthSource source(s_result->calibration, params);
    cv::Mat left, right;
    cv::cvtColor((*s_lefts)[0], left, cv::COLOR_GRAY2BGR);
    cv::cvtColor((*s_rights)[0], right, cv::COLOR_GRAY2BGR);
    const StereoRgbdFrame frame = source.compute(left, right);
    ASSERT_EQ(frame.cloud.xyz.size(), left.size());
    EXPECT_FALSE(source.meteringImage().empty());
    // Board depth from its triangulated corners, then the cloud's median depth over the
    // board's bounding box must agree with it.
    const StereoRectifier &rect = source.rectifier();
    const auto l = rect.rectifyLeftPoints(s_result->leftCorners[0]);
    const auto r = rect.rectifyRightPoints(s_result->rightCorners[0]);
    std::vector<double> boardZ;
    for (std::size_t i = 0; i < l.size(); ++i)
        boardZ.push_back(rect.focalLength() * rect.baseline() /
                         static_cast<double>(l[i].x - r[i].x));
    std::sort(boardZ.begin(), boardZ.end());
    const cv::Rect box = cv::boundingRect(l) & cv::Rect(0, 0, left.cols, left.rows);
    std::vector<float> cloudZ;
    for (int y = box.y; y < box.y + box.height; ++y)
        for (int x = box.x; x < box.x + box.width; ++x) {
            const float z = frame.cloud.xyz.at<cv::Vec3f>(y, x)[2];
            if (std::isfinite(z))
                cloudZ.push_back(z);
        }
    ASSERT_GT(cloudZ.size(), box.area() / 4u);
    std::nth_element(cloudZ.begin(), cloudZ.begin() + static_cast<long>(cloudZ.size() / 2),
                     cloudZ.end());
    EXPECT_NEAR(cloudZ[cloudZ.size() / 2], boardZ[boardZ.size() / 2],
                0.1 * boardZ[boardZ.size() / 2]);
}
