// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/procam_calibration.h"

#include "calibrate_cli.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace quadrobot::vision;
namespace fs = std::filesystem;

namespace {

const fs::path kGrayCode = fs::path(QUADROBOT_SHARED_DATA_DIR) / "procam" / "graycode";

double rel(double value, double truth) {
    return std::abs(value - truth) / std::abs(truth);
}

// Intrinsics "within 1 %": focal lengths and principal point, each relative to its true value.
void expectIntrinsicsWithin(const PinholeModel &got, const PinholeModel &truth, double tol,
                            const char *what) {
    EXPECT_LT(rel(got.K(0, 0), truth.K(0, 0)), tol) << what << " fx " << got.K(0, 0);
    EXPECT_LT(rel(got.K(1, 1), truth.K(1, 1)), tol) << what << " fy " << got.K(1, 1);
    EXPECT_LT(rel(got.K(0, 2), truth.K(0, 2)), tol) << what << " cx " << got.K(0, 2);
    EXPECT_LT(rel(got.K(1, 2), truth.K(1, 2)), tol) << what << " cy " << got.K(1, 2);
}

fs::path tempDir(const std::string &name) {
    const fs::path dir =
        fs::temp_directory_path() / ("quadrobot_procam_" + name + "_" + std::to_string(::getpid()));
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
    // 9 views spread over both images pin the principal points down (no tool warning).
    EXPECT_FALSE(principalPointUncertain(c.camera, c.cameraStd)) << c.cameraStd;
    EXPECT_FALSE(principalPointUncertain(c.projector, c.projectorStd)) << c.projectorStd;
    EXPECT_LE(c.projectorRms, 1.0);
    EXPECT_LE(c.stereoRms, 1.0);
    // Extrinsics: translation within 2 % of the 121 mm baseline, rotation within 0.3 deg.
    EXPECT_LT(cv::norm(c.T_cp - truth.T_cp), 0.02 * cv::norm(truth.T_cp)) << cv::Mat(c.T_cp);
    cv::Vec3d dr;
    cv::Rodrigues(cv::Mat(c.R_cp * truth.R_cp.t()), dr);
    EXPECT_LT(cv::norm(dr) * 180 / CV_PI, 0.3);
    std::printf("[ synthetic dots ] camera f %.1f %.1f c %.1f %.1f (true 1050 1046 485 362) "
                "projector f %.1f %.1f c %.1f %.1f (true 1800 1790 520 700) rms cam %.3f "
                "proj %.3f stereo %.3f px, T %.1f %.1f %.1f mm, sigma c camera %.2f %.2f "
                "projector %.2f %.2f px\n",
                c.camera.K(0, 0), c.camera.K(1, 1), c.camera.K(0, 2), c.camera.K(1, 2),
                c.projector.K(0, 0), c.projector.K(1, 1), c.projector.K(0, 2), c.projector.K(1, 2),
                c.cameraRms, c.projectorRms, c.stereoRms, c.T_cp[0], c.T_cp[1], c.T_cp[2],
                c.cameraStd[2], c.cameraStd[3], c.projectorStd[2], c.projectorStd[3]);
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
    c.projectorStd = {3.5, 3.25, 1.5, 40.25};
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
    EXPECT_DOUBLE_EQ(back.projectorStd[3], 40.25);
    fs::remove_all(file.parent_path());
}

TEST(ProcamCalibrationFile, MissingAndBrokenFilesNameTheProblem) {
    ProcamCalibration c;
    std::string error;
    EXPECT_FALSE(loadCalibration("/nonexistent/procam.yml", &c, &error));
    EXPECT_EQ(error, "/nonexistent/procam.yml: no such file");
    const fs::path file = tempDir("broken") / "broken.yml";
    std::ofstream(file)
        << "%YAML:1.0\n---\ncamera_matrix: !!opencv-matrix\n   rows: 3\n"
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
namespace {

struct GrayCodeReal {
    std::vector<GrayCodeCapture> captures;
    GrayCodeParams params;
    cv::Mat refProj, refProjDist, refCam, refT, refR;
    double refRms = 0;
};

bool loadGrayCodeReal(GrayCodeReal *g, std::string *why) {
    if (!fs::exists(kGrayCode / "calibration_result.xml")) {
        *why = "no Gray-code captures in " + kGrayCode.string();
        return false;
    }
    std::vector<fs::path> dirs;
    for (const auto &entry : fs::directory_iterator(kGrayCode))
        if (entry.path().filename().string().rfind("capture_", 0) == 0)
            dirs.push_back(entry.path());
    std::sort(dirs.begin(), dirs.end());
    for (const fs::path &d : dirs) {
        GrayCodeCapture c;
        EXPECT_TRUE(loadGrayCodeCapture(d.string(), &c, why)) << *why;
        g->captures.push_back(std::move(c));
    }
    g->params.projector = {2048, 1536}; // the README's 9x7 corners, 75 mm, thresholds 40 / 5
    g->params.step = 2;
    cv::FileStorage ref((kGrayCode / "calibration_result.xml").string(), cv::FileStorage::READ);
    ref["proj_int"] >> g->refProj;
    ref["proj_dist"] >> g->refProjDist;
    ref["cam_int"] >> g->refCam;
    ref["translation"] >> g->refT;
    ref["roration"] >> g->refR; // sic, the reference file's spelling
    ref["rms"] >> g->refRms;
    return true;
}

// Tilt about the x axis of R_cp, degrees (where the projector's principal-point row trades).
double tiltDeg(const cv::Mat &r) {
    return std::asin(r.at<double>(1, 2)) * 180.0 / CV_PI;
}

} // namespace

TEST(ProcamGrayCode, RealCapturesMatchTheReferenceProjector) {
    GrayCodeReal g;
    std::string why;
    if (!loadGrayCodeReal(&g, &why))
        GTEST_SKIP() << why;
    ASSERT_GE(g.captures.size(), 3u);
    ProcamCalibration c;
    std::string error;
    std::vector<std::string> skipped;
    ASSERT_TRUE(calibrateGrayCode(g.captures, g.params, &c, &error, &skipped)) << error;
    EXPECT_TRUE(skipped.empty()) << skipped.front();
    EXPECT_EQ(c.views, static_cast<int>(g.captures.size()));
    // Focal lengths within 5 %; the principal point is not (docs/procam.md): 3 poses leave it
    // in a valley with the projector's tilt, and the tool says so (sigma > 2 % of the image).
    EXPECT_LT(rel(c.projector.K(0, 0), g.refProj.at<double>(0, 0)), 0.05);
    EXPECT_LT(rel(c.projector.K(1, 1), g.refProj.at<double>(1, 1)), 0.05);
    EXPECT_LT(rel(c.camera.K(0, 0), g.refCam.at<double>(0, 0)), 0.05);
    EXPECT_LT(rel(c.camera.K(1, 1), g.refCam.at<double>(1, 1)), 0.05);
    EXPECT_TRUE(principalPointUncertain(c.projector, c.projectorStd)) << c.projectorStd;
    EXPECT_LT(c.stereoRms, g.refRms);
    const cv::Vec3d tRef(g.refT.at<double>(0), g.refT.at<double>(1), g.refT.at<double>(2));
    std::printf("[ graycode real ] projector f %.1f %.1f c %.1f %.1f (sigma c %.1f %.1f; "
                "reference %.1f %.1f %.1f %.1f); camera f %.1f %.1f c %.1f %.1f (reference "
                "%.1f %.1f %.1f %.1f); T_cp %.1f %.1f %.1f mm (reference %.1f %.1f %.1f); rms "
                "camera %.3f projector %.3f stereo %.3f px (reference stereo %.3f)\n",
                c.projector.K(0, 0), c.projector.K(1, 1), c.projector.K(0, 2), c.projector.K(1, 2),
                c.projectorStd[2], c.projectorStd[3], g.refProj.at<double>(0, 0),
                g.refProj.at<double>(1, 1), g.refProj.at<double>(0, 2), g.refProj.at<double>(1, 2),
                c.camera.K(0, 0), c.camera.K(1, 1), c.camera.K(0, 2), c.camera.K(1, 2),
                g.refCam.at<double>(0, 0), g.refCam.at<double>(1, 1), g.refCam.at<double>(0, 2),
                g.refCam.at<double>(1, 2), c.T_cp[0], c.T_cp[1], c.T_cp[2], tRef[0], tRef[1],
                tRef[2], c.cameraRms, c.projectorRms, c.stereoRms, g.refRms);
}

// Why cx (and cy) differ from the reference, shown on the data rather than tuned away:
//  1. the reference tool passes the projector's (height, width) as OpenCV's image size, so its
//     principal point starts at (767.5, 1023.5) instead of (1023.5, 767.5), and OpenCV's
//     default 30 iterations stop before the minimum: the answer depends on where it started;
//  2. iterated to convergence, both starts meet; but the minimum lies in a flat valley: with
//     the principal point held at the reference's, the same 3 poses give the reference's focal
//     lengths, T_cp and tilt, at an RMS only ~0.1 px higher.
TEST(ProcamGrayCode, ThreePosesLeaveThePrincipalPointInAValleyWithTheTilt) {
    GrayCodeReal g;
    std::string why;
    if (!loadGrayCodeReal(&g, &why))
        GTEST_SKIP() << why;
    std::vector<ProcamView> views;
    std::vector<std::vector<cv::Point3f>> obj;
    std::vector<std::vector<cv::Point2f>> proj, cam;
    for (const GrayCodeCapture &capture : g.captures) {
        ProcamView v;
        ASSERT_TRUE(grayCodeView(capture, g.params, &v, &why)) << why;
        obj.push_back(v.projObject);
        proj.push_back(v.projImage);
        cam.push_back(v.projCamera);
        views.push_back(std::move(v));
    }
    auto solve = [&](cv::Size start, cv::TermCriteria until, double *rms) {
        cv::Mat k, d;
        std::vector<cv::Mat> r, t;
        *rms = cv::calibrateCamera(obj, proj, start, k, d, r, t, 0, until);
        return cv::Point2d(k.at<double>(0, 2), k.at<double>(1, 2));
    };
    const cv::TermCriteria opencvDefault(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 30,
                                         DBL_EPSILON);
    const cv::TermCriteria converged(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 1000, 1e-12);
    double rmsOurs30 = 0, rmsRef30 = 0, rmsOurs = 0, rmsRef = 0;
    const cv::Point2d ours30 = solve({2048, 1536}, opencvDefault, &rmsOurs30);
    const cv::Point2d ref30 = solve({1536, 2048}, opencvDefault, &rmsRef30);
    const cv::Point2d oursC = solve({2048, 1536}, converged, &rmsOurs);
    const cv::Point2d refC = solve({1536, 2048}, converged, &rmsRef);
    EXPECT_GT(ours30.x - ref30.x, 50) << "30 iterations: the start decides cx";
    EXPECT_LT(cv::norm(oursC - refC), 1.0) << "converged: both starts meet";
    EXPECT_LT(rmsOurs, std::min(rmsOurs30, rmsRef30) - 0.05);

    // The valley: principal point held at the reference's, everything else solved.
    cv::Mat k = g.refProj.clone(), d = cv::Mat::zeros(1, 5, CV_64F);
    std::vector<cv::Mat> r, t;
    const double rmsAtRef = cv::calibrateCamera(
        obj, proj, {2048, 1536}, k, d, r, t,
        cv::CALIB_USE_INTRINSIC_GUESS | cv::CALIB_FIX_PRINCIPAL_POINT, converged);
    ProcamCalibration c;
    ASSERT_TRUE(
        calibrateViews(views, g.captures.front().images.front().size(), {2048, 1536}, &c, &why))
        << why;
    cv::Mat kc(c.camera.K), dc(1, 5, CV_64F, c.camera.D.val), rcp, tcp, e, f;
    const double stereoAtRef = cv::stereoCalibrate(obj, cam, proj, kc, dc, k, d, {1280, 1024}, rcp,
                                                   tcp, e, f, cv::CALIB_FIX_INTRINSIC, converged);
    EXPECT_LT(rel(k.at<double>(0, 0), g.refProj.at<double>(0, 0)), 0.02);
    EXPECT_LT(rel(k.at<double>(1, 1), g.refProj.at<double>(1, 1)), 0.02);
    EXPECT_LT(cv::norm(tcp, g.refT), 0.05 * cv::norm(g.refT)) << tcp;
    EXPECT_LT(std::abs(tiltDeg(rcp) - tiltDeg(g.refR)), 0.5);
    EXPECT_LT(rmsAtRef - rmsOurs, 0.15) << "the valley is flat to a tenth of a pixel";
    std::printf("[ graycode valley ] 30 iterations: c (%.1f %.1f) rms %.3f from (1023.5 767.5), "
                "(%.1f %.1f) rms %.3f from the reference's (767.5 1023.5); converged (%.1f "
                "%.1f) rms %.3f; c held at the reference's: f %.1f %.1f rms %.3f, stereo %.3f, "
                "T_cp %.1f %.1f %.1f, tilt %.2f deg (reference %.2f)\n",
                ours30.x, ours30.y, rmsOurs30, ref30.x, ref30.y, rmsRef30, oursC.x, oursC.y,
                rmsOurs, k.at<double>(0, 0), k.at<double>(1, 1), rmsAtRef, stereoAtRef,
                tcp.at<double>(0), tcp.at<double>(1), tcp.at<double>(2), tiltDeg(rcp),
                tiltDeg(g.refR));
}

// The command line on recorded folders (issue 11: non-interactive use): each folder is a
// board held still (2 fps, 3 frames = 1 s), the projected grid placed by projected_origin.txt.
TEST(QuadrobotCalibrate, DotsFromStillRecordingsRecoverTheSimulatedPair) {
    ProcamSimulator sim(ProcamSimulator::defaultParams());
    const auto views = sim.views(9);
    ASSERT_EQ(views.size(), 9u);
    const fs::path dir = tempDir("cli_dots");
    std::string captures;
    for (size_t i = 0; i < views.size(); ++i) {
        const fs::path d = dir / ("view_" + std::to_string(i));
        char origin[96];
        std::snprintf(origin, sizeof origin, "%.4f %.4f %.4f", views[i].pattern.projectedOrigin.x,
                      views[i].pattern.projectedOrigin.y, views[i].pattern.projectedSpacingPx);
        quadrobot::vision::test::writeStillRecording(d, sim.render(views[i]), 3, origin);
        captures += " " + d.string();
    }
    const fs::path out = dir / "procam.yml";
    const auto r = quadrobot::vision::test::runCalibrate(
        "--method dots --captures" + captures +
        " --board 4x11 --square-mm 20 --projector 1024x768 --fps 2 --out " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    // One view per still second and folder, no more.
    EXPECT_EQ(quadrobot::vision::test::countLines(r.output, "view "), 9) << r.output;
    EXPECT_NE(r.output.find("RMS camera"), std::string::npos);
    EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
    ProcamCalibration c;
    std::string error;
    ASSERT_TRUE(loadCalibration(out.string(), &c, &error)) << error;
    EXPECT_EQ(c.method, "dots");
    EXPECT_EQ(c.views, 9);
    expectIntrinsicsWithin(c.camera, sim.params().truth.camera, 0.01, "camera");
    expectIntrinsicsWithin(c.projector, sim.params().truth.projector, 0.01, "projector");

    // A moving board (every frame different) gives no view and says why.
    const fs::path moving = dir / "moving";
    fs::create_directories(moving);
    for (int i = 0; i < 3; ++i)
        cv::imwrite((moving / ("frame_" + std::to_string(i) + ".png")).string(),
                    sim.render(views[static_cast<size_t>(i)]));
    const auto none = quadrobot::vision::test::runCalibrate(
        "--method dots --captures " + moving.string() +
        " --board 4x11 --square-mm 20 --projector 1024x768 --fps 2 --out " + out.string());
    EXPECT_EQ(none.exitCode, 1);
    EXPECT_NE(none.output.find("never still for 1 s"), std::string::npos) << none.output;
    fs::remove_all(dir);
}

TEST(QuadrobotCalibrate, BadArgumentsAndFilesSayWhat) {
    const auto missing =
        quadrobot::vision::test::runCalibrate("--method dots --captures /tmp --out /tmp/x.yml");
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.output.find("missing or invalid: --board COLSxROWS --square-mm N "
                                  "--projector WxH"),
              std::string::npos)
        << missing.output;
    const fs::path dir = tempDir("cli_bad");
    std::ofstream(dir / "projected_origin.txt") << "left top\n";
    const auto bad = quadrobot::vision::test::runCalibrate(
        "--method dots --captures " + dir.string() +
        " --board 4x11 --square-mm 20 --projector 1024x768 --out " + (dir / "o.yml").string());
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.output.find((dir / "projected_origin.txt").string() + ":1:1: expected"),
              std::string::npos)
        << bad.output;
    EXPECT_FALSE(fs::exists(dir / "o.yml"));
    fs::remove_all(dir);
}
