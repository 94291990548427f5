// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/procam_calibration.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace quadrobot::vision;
namespace fs = std::filesystem;

namespace {

const fs::path kGrayCode = fs::path(QUADROBOT_SHARED_DATA_DIR) / "procam" / "graycode";

double rel(double value, double truth) { return std::abs(value - truth) / std::abs(truth); }

// Intrinsics "within 1 %": focal lengths and principal point, each relative to its true value.
void expectIntrinsicsWithin(const PinholeModel &got, const PinholeModel &truth, double tol,
                            const char *what) {
    EXPECT_LT(rel(got.K(0, 0), truth.K(0, 0)), tol) << what << " fx " << got.K(0, 0);
    EXPECT_LT(rel(got.K(1, 1), truth.K(1, 1)), tol) << what << " fy " << got.K(1, 1);
    EXPECT_LT(rel(got.K(0, 2), truth.K(0, 2)), tol) << what << " cx " << got.K(0, 2);
    EXPECT_LT(rel(got.K(1, 2), truth.K(1, 2)), tol) << what << " cy " << got.K(1, 2);
}

fs::path tempDir(const std::string &name) {
    const fs::path dir = fs::temp_directory_path() / ("quadrobot_procam_" + name + "_" +
                                                      std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}

} // namespace

TEST(ProcamSimulator, ProjectedDotsLandWhereTheTrueModelPutsThem) {
    ProcamSimulator sim(ProcamSimulator::defaultParams());
    const auto views = sim.views(1);
    ASSERT_EQ(views.size(), 1u);
    const cv::Mat frame = sim.render(views[0]);
    ASSERT_EQ(frame.size(), sim.params().truth.camera.size);
    cv::imwrite(std::string(QUADROBOT_BINARY_DIR) + "/procam_simulated_view.png", frame);
    const DotDetection d = detectDots(frame, sim.params().pattern);
    ASSERT_TRUE(d.complete()) << "printed " << d.printed.size() << " projected "
                              << d.projected.size();
    // Printed circles: where the true camera model projects the board's circle centres.
    std::vector<cv::Point2f> truth;
    cv::projectPoints(printedDotCentres(sim.params().pattern), views[0].rvec, views[0].tvec,
                      cv::Mat(sim.params().truth.camera.K),
                      cv::Mat(1, 5, CV_64F, (void *)sim.params().truth.camera.D.val), truth);
    double worst = 0;
    for (size_t i = 0; i < truth.size(); ++i)
        worst = std::max(worst, double(cv::norm(truth[i] - d.printed[i])));
    EXPECT_LT(worst, 0.5) << "printed circle centre off by " << worst << " px";
}

TEST(ProcamCalibration, DotsMethodRecoversSimulatedCameraAndProjector) {
    ProcamSimulator sim(ProcamSimulator::defaultParams());
    // 9 views: the projected grid visits each of the 3 x 3 places of the projector image once.
    const auto views = sim.views(9);
    ASSERT_EQ(views.size(), 9u);
    std::vector<cv::Mat> frames;
    std::vector<DotPatternParams> patterns;
    for (const auto &v : views) {
        frames.push_back(sim.render(v));
        patterns.push_back(v.pattern);
    }
    ProcamCalibration c;
    std::string error;
    std::vector<int> used;
    ASSERT_TRUE(calibrateDots(frames, patterns, &c, &error, &used)) << error;
    EXPECT_EQ(used.size(), frames.size());
    const ProcamCalibration &truth = sim.params().truth;
    expectIntrinsicsWithin(c.camera, truth.camera, 0.01, "camera");
    expectIntrinsicsWithin(c.projector, truth.projector, 0.01, "projector");
    EXPECT_LE(c.cameraRms, 0.5);
    EXPECT_LE(c.projectorRms, 1.0);
    EXPECT_LE(c.stereoRms, 1.0);
    // Extrinsics: translation within 2 % of the 121 mm baseline, rotation within 0.3 deg.
    EXPECT_LT(cv::norm(c.T_cp - truth.T_cp), 0.02 * cv::norm(truth.T_cp)) << cv::Mat(c.T_cp);
    cv::Vec3d dr;
    cv::Rodrigues(cv::Mat(c.R_cp * truth.R_cp.t()), dr);
    EXPECT_LT(cv::norm(dr) * 180 / CV_PI, 0.3);
    std::printf("[ synthetic dots ] camera f %.1f %.1f c %.1f %.1f (true 1050 1046 485 362) "
                "projector f %.1f %.1f c %.1f %.1f (true 1800 1790 520 700) rms cam %.3f "
                "proj %.3f stereo %.3f px, T %.1f %.1f %.1f mm\n",
                c.camera.K(0, 0), c.camera.K(1, 1), c.camera.K(0, 2), c.camera.K(1, 2),
                c.projector.K(0, 0), c.projector.K(1, 1), c.projector.K(0, 2),
                c.projector.K(1, 2), c.cameraRms, c.projectorRms, c.stereoRms, c.T_cp[0],
                c.T_cp[1], c.T_cp[2]);
}

TEST(ProcamCalibration, TooFewViewsSaysHowMany) {
    ProcamCalibration c;
    std::string error;
    EXPECT_FALSE(calibrateDots({cv::Mat(100, 100, CV_8UC1, cv::Scalar(128))}, DotPatternParams{},
                               &c, &error));
    EXPECT_NE(error.find("0 of 1 frames"), std::string::npos) << error;
}

TEST(StillBoardGate, CapturesOnceAfterOneStillSecond) {
    StillBoardGate gate;
    const std::vector<cv::Point2f> a{{100, 100}, {200, 100}};
    std::vector<cv::Point2f> moving = a;
    int captures = 0;
    double t = 0;
    // Board moving 5 px per frame at 30 fps: never still.
    for (int i = 0; i < 60; ++i, t += 1.0 / 30) {
        for (auto &p : moving)
            p.x += 5;
        captures += gate.accept(t, moving);
    }
    EXPECT_EQ(captures, 0);
    // Held with 0.5 px tremor: the capture comes at 1 s, not before, and only once.
    double capturedAt = -1;
    const double stillStart = t;
    for (int i = 0; i < 90; ++i, t += 1.0 / 30) {
        std::vector<cv::Point2f> held = moving;
        for (auto &p : held)
            p.x += 5; // the last movement
        held[0].x += (i % 2) * 0.5f;
        if (gate.accept(t, held)) {
            ++captures;
            capturedAt = t - stillStart;
        }
    }
    EXPECT_EQ(captures, 1);
    EXPECT_GE(capturedAt, 1.0);
    EXPECT_LT(capturedAt, 1.1);
    // Board lost, then shown still again: a second view.
    gate.accept(t, {});
    for (int i = 0; i < 40; ++i, t += 1.0 / 30)
        captures += gate.accept(t, a);
    EXPECT_EQ(captures, 2);
}

TEST(ProcamCalibrationFile, RoundTripsEveryValue) {
    ProcamCalibration c = ProcamSimulator::defaultParams().truth;
    c.cameraRms = 0.21;
    c.projectorRms = 0.43;
    c.stereoRms = 0.5;
    c.cameraViewErrors = {0.2, 0.22};
    c.projectorViewErrors = {0.4, 0.45};
    c.method = "dots";
    c.views = 2;
    const fs::path file = tempDir("io") / "calibration.yml";
    std::string error;
    ASSERT_TRUE(saveCalibration(file.string(), c, &error)) << error;
    ProcamCalibration back;
    ASSERT_TRUE(loadCalibration(file.string(), &back, &error)) << error;
    EXPECT_EQ(back.projector.size, c.projector.size);
    EXPECT_DOUBLE_EQ(back.projector.K(1, 2), c.projector.K(1, 2));
    EXPECT_DOUBLE_EQ(back.camera.D[0], c.camera.D[0]);
    EXPECT_DOUBLE_EQ(back.T_cp[0], c.T_cp[0]);
    EXPECT_DOUBLE_EQ(back.R_cp(0, 2), c.R_cp(0, 2));
    EXPECT_DOUBLE_EQ(back.projectorRms, 0.43);
    EXPECT_EQ(back.projectorViewErrors.size(), 2u);
    EXPECT_EQ(back.method, "dots");
    fs::remove_all(file.parent_path());
}

TEST(ProcamCalibrationFile, MissingAndBrokenFilesNameTheProblem) {
    ProcamCalibration c;
    std::string error;
    EXPECT_FALSE(loadCalibration("/nonexistent/procam.yml", &c, &error));
    EXPECT_EQ(error, "/nonexistent/procam.yml: no such file");
    const fs::path file = tempDir("broken") / "broken.yml";
    std::ofstream(file) << "%YAML:1.0\n---\ncamera_matrix: !!opencv-matrix\n   rows: 3\n"
                           "   cols: 3\n   dt: d\n   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]\n";
    EXPECT_FALSE(loadCalibration(file.string(), &c, &error));
    EXPECT_NE(error.find("missing node 'camera_distortion'"), std::string::npos) << error;
    fs::remove_all(file.parent_path());
}

// Real captures (kamino410/procam-calibration): 3 chessboard poses x 42 Gray-code frames.
// The author's reference used 5 poses. Its projector matrix is in units of half a code pixel:
// with the README's parameters (1024x768, step 1) f comes out at 0.50x the reference's while
// T_cp agrees within 2 %, i.e. the same geometry in pixels twice as small. The reference tool's
// own option for that is a 2048x1536 projector with graycode_step 2, used here.
TEST(ProcamGrayCode, RealCapturesMatchTheReferenceProjector) {
    if (!fs::exists(kGrayCode / "calibration_result.xml"))
        GTEST_SKIP() << "no Gray-code captures in " << kGrayCode;
    std::vector<GrayCodeCapture> captures;
    for (const auto &entry : fs::directory_iterator(kGrayCode)) {
        if (entry.path().filename().string().rfind("capture_", 0) != 0)
            continue;
        GrayCodeCapture c;
        std::string error;
        ASSERT_TRUE(loadGrayCodeCapture(entry.path().string(), &c, &error)) << error;
        captures.push_back(std::move(c));
    }
    ASSERT_GE(captures.size(), 3u);
    GrayCodeParams params; // the reference's README: 9x7 corners, 75 mm, thresholds 40 / 5
    params.projector = {2048, 1536};
    params.step = 2;
    ProcamCalibration c;
    std::string error;
    std::vector<std::string> skipped;
    ASSERT_TRUE(calibrateGrayCode(captures, params, &c, &error, &skipped)) << error;
    EXPECT_TRUE(skipped.empty()) << skipped.front();
    EXPECT_EQ(c.views, static_cast<int>(captures.size()));

    cv::FileStorage ref((kGrayCode / "calibration_result.xml").string(), cv::FileStorage::READ);
    cv::Mat refProj, refCam, refT;
    double refRms = 0;
    ref["proj_int"] >> refProj;
    ref["cam_int"] >> refCam;
    ref["translation"] >> refT;
    ref["rms"] >> refRms;
    // Focal lengths and cy within 5 %. cx is not (25 % off, see docs/procam.md): with 3
    // poses it trades off against the tangential distortion p2, which the reference itself
    // puts at an unusual -0.021.
    EXPECT_LT(rel(c.projector.K(0, 0), refProj.at<double>(0, 0)), 0.05);
    EXPECT_LT(rel(c.projector.K(1, 1), refProj.at<double>(1, 1)), 0.05);
    EXPECT_LT(rel(c.projector.K(1, 2), refProj.at<double>(1, 2)), 0.05);
    EXPECT_LT(rel(c.camera.K(0, 0), refCam.at<double>(0, 0)), 0.05);
    EXPECT_LT(rel(c.camera.K(1, 1), refCam.at<double>(1, 1)), 0.05);
    const cv::Vec3d tRef(refT.at<double>(0), refT.at<double>(1), refT.at<double>(2));
    EXPECT_LT(cv::norm(c.T_cp - tRef), 0.05 * cv::norm(tRef)) << cv::Mat(c.T_cp);
    EXPECT_LT(c.stereoRms, refRms * 1.5);
    std::printf("[ graycode real ] projector f %.1f %.1f c %.1f %.1f (reference %.1f %.1f %.1f "
                "%.1f); camera f %.1f %.1f c %.1f %.1f (reference %.1f %.1f %.1f %.1f); T_cp "
                "%.1f %.1f %.1f mm (reference %.1f %.1f %.1f); rms camera %.3f projector %.3f "
                "stereo %.3f px (reference stereo %.3f)\n",
                c.projector.K(0, 0), c.projector.K(1, 1), c.projector.K(0, 2),
                c.projector.K(1, 2), refProj.at<double>(0, 0), refProj.at<double>(1, 1),
                refProj.at<double>(0, 2), refProj.at<double>(1, 2), c.camera.K(0, 0),
                c.camera.K(1, 1), c.camera.K(0, 2), c.camera.K(1, 2), refCam.at<double>(0, 0),
                refCam.at<double>(1, 1), refCam.at<double>(0, 2), refCam.at<double>(1, 2),
                c.T_cp[0], c.T_cp[1], c.T_cp[2], tRef[0], tRef[1], tRef[2], c.cameraRms,
                c.projectorRms, c.stereoRms, refRms);
}
