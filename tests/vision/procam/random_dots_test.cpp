// SPDX-License-Identifier: GPL-3.0-or-later
// Yang et al. 2016 random-dot boards (issue 11): the coordinate files, LGC matching, and the
// whole calibration on the simulated camera-projector pair rendering those very patterns.
#include "quadrobot/vision/procam_random_dots.h"

#include "calibrate_cli.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

using namespace quadrobot::vision;
namespace fs = std::filesystem;

namespace {

const fs::path kYang = fs::path(QUADROBOT_SHARED_DATA_DIR) / "procam" / "yang2016_lgc_patterns";

double rel(double value, double truth) {
    return std::abs(value - truth) / std::abs(truth);
}

bool loadB4(RandomDotParams *p, std::string *why) {
    return loadRandomDotPattern((kYang / "B4" / "B4Pattern.txt").string(), &p->printed, why) &&
           loadRandomDotPattern((kYang / "B4" / "B4PatternProjected.txt").string(), &p->projected,
                                why);
}

struct Pose {
    cv::Vec3d rvec, tvec;
    RandomDotParams params;
};

// Fraction of the projected dots that land on the board (through the true projector model).
double onBoardShare(const ProcamSimulator &sim, const Pose &pose) {
    const ProcamCalibration &t = sim.params().truth;
    std::vector<cv::Point2f> rays;
    cv::undistortPoints(randomDotProjectorPixels(pose.params), rays, cv::Mat(t.projector.K),
                        cv::Mat(1, 5, CV_64F, const_cast<double *>(t.projector.D.val)));
    cv::Matx33d rb;
    cv::Rodrigues(pose.rvec, rb);
    const cv::Matx33d rpc = t.R_cp.t();
    const cv::Vec3d origin = -(rpc * t.T_cp);
    const cv::Vec3d n = rb * cv::Vec3d(0, 0, 1), ex = rb * cv::Vec3d(1, 0, 0),
                    ey = rb * cv::Vec3d(0, 1, 0);
    int on = 0;
    for (const cv::Point2f &r : rays) {
        const cv::Vec3d d = rpc * cv::Vec3d(r.x, r.y, 1.0);
        const cv::Vec3d p = origin + (n.dot(pose.tvec - origin) / n.dot(d)) * d - pose.tvec;
        const double bx = p.dot(ex), by = p.dot(ey);
        // 8 mm inside the edge: a dot on the edge is half lost
        on += bx > 8 && by > 8 && bx < sim.params().boardMm.width - 8 &&
              by < sim.params().boardMm.height - 8;
    }
    return double(on) / double(rays.size());
}

// \a count seeded poses of the B4 board, the projected pattern at 3 x 3 places of the
// projector image, the board held where that pattern lands, whole board in the camera view.
std::vector<Pose> poses(const ProcamSimulator &sim, const RandomDotParams &base, int count) {
    const ProcamCalibration &t = sim.params().truth;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> tilt(-0.4, 0.4), spin(-0.2, 0.2), dist(650, 950),
        shift(-40, 40);
    const std::vector<cv::Point3f> board = randomDotBoardPoints(base);
    std::vector<Pose> out;
    for (int v = 0; v < count; ++v) {
        Pose pose;
        pose.params = base;
        const double s = base.projectedScalePx;
        const double w = s * base.projected.extent.width, h = s * base.projected.extent.height;
        const double fx = base.projector.width - w, fy = base.projector.height - h;
        pose.params.projectedOrigin = {fx * (0.05 + 0.45 * (v % 3)),
                                       fy * (0.05 + 0.45 * ((v / 3) % 3))};
        std::vector<cv::Point2f> c{{float(pose.params.projectedOrigin.x + w / 2),
                                    float(pose.params.projectedOrigin.y + h / 2)}},
            ray;
        cv::undistortPoints(c, ray, cv::Mat(t.projector.K),
                            cv::Mat(1, 5, CV_64F, const_cast<double *>(t.projector.D.val)));
        cv::Vec3d axis = t.R_cp.t() * cv::Vec3d(ray[0].x, ray[0].y, 1.0);
        axis /= cv::norm(axis);
        const cv::Vec3d projCentre = -(t.R_cp.t() * t.T_cp);
        for (int attempt = 0; attempt < 20000; ++attempt) {
            cv::Matx33d rt, rr;
            cv::Rodrigues(cv::Vec3d(tilt(rng), tilt(rng), 0), rt);
            cv::Rodrigues(cv::Vec3d(0, 0, spin(rng)), rr);
            const cv::Matx33d rb = rt * rr;
            cv::Rodrigues(cv::Mat(rb), pose.rvec);
            const cv::Vec3d target =
                projCentre + dist(rng) * axis + cv::Vec3d(shift(rng), shift(rng), 0);
            pose.tvec = target - rb * cv::Vec3d(sim.params().boardMm.width / 2,
                                                sim.params().boardMm.height / 2, 0);
            std::vector<cv::Point3f> cam;
            for (const cv::Point3f &b : board) {
                const cv::Vec3d x = rb * cv::Vec3d(b.x, b.y, 0) + pose.tvec;
                cam.emplace_back(float(x[0]), float(x[1]), float(x[2]));
            }
            bool inside = true;
            for (const cv::Point2f &q : t.camera.project(cam))
                inside = inside && q.x > 20 && q.y > 20 && q.x < t.camera.size.width - 20 &&
                         q.y < t.camera.size.height - 20;
            if (inside && onBoardShare(sim, pose) > 0.5) {
                out.push_back(pose);
                break;
            }
        }
    }
    return out;
}

ProcamSimulator b4Simulator(const RandomDotParams &p) {
    ProcamSimulator::Params sp = ProcamSimulator::defaultParams();
    sp.boardMm = {p.printed.extent.width * p.unitMm, p.printed.extent.height * p.unitMm};
    for (const cv::Point3f &b : randomDotBoardPoints(p))
        sp.printedDotsMm.emplace_back(b.x, b.y);
    sp.printedDotRadiusMm = p.dotRadiusUnits * p.unitMm;
    return ProcamSimulator(sp);
}

RandomDotParams b4Params(const ProcamSimulator::Params &sp, const RandomDotParams &files) {
    RandomDotParams p = files;
    p.projector = sp.truth.projector.size;
    // 0.17 px per 0.1 mm unit: the projected B4 pattern spans 600 x 425 projector px, about
    // the board's size where the board is held (0.65-0.95 m, projector f 1800 px).
    p.projectedScalePx = 0.17;
    return p;
}

} // namespace

TEST(RandomDotPattern, ReadsYangsFilesAndNamesBadLines) {
    RandomDotParams p;
    std::string why;
    if (!fs::exists(kYang / "B4" / "B4Pattern.txt"))
        GTEST_SKIP() << "no Yang et al. patterns in " << kYang;
    ASSERT_TRUE(loadB4(&p, &why)) << why;
    EXPECT_EQ(p.printed.points.size(), 100u);
    EXPECT_EQ(p.projected.points.size(), 100u);
    EXPECT_DOUBLE_EQ(p.printed.extent.width, 3530);
    EXPECT_FLOAT_EQ(p.printed.points[0].x, 850); // first dot of B4Pattern.txt
    // The dots of B4Pattern.png are where the file says (its first dot row: y = 69).
    const std::vector<cv::Point3f> mm = randomDotBoardPoints(p);
    EXPECT_NEAR(mm[0].x, 85.0, 1e-4);

    const fs::path bad =
        fs::temp_directory_path() / ("quadrobot_yang_" + std::to_string(::getpid()) + ".txt");
    std::ofstream(bad) << "0 0 3530 2500\n3\n1 2\n3 4\n";
    EXPECT_FALSE(loadRandomDotPattern(bad.string(), &p.printed, &why));
    EXPECT_EQ(why, bad.string() + ":2:1: expected the number of dots (at least 4)");
    std::ofstream(bad) << "0 0 3530 2500\n5\n1 2\n3 4\nx 5\n";
    EXPECT_FALSE(loadRandomDotPattern(bad.string(), &p.printed, &why));
    EXPECT_EQ(why, bad.string() + ":5:1: expected a dot \"x y\"");
    fs::remove(bad);
}

TEST(RandomDotMatching, FindsEveryDotUnderPerspectiveWithMissingAndExtraDots) {
    RandomDotParams p;
    std::string why;
    if (!loadB4(&p, &why))
        GTEST_SKIP() << why;
    std::vector<cv::Point2f> model;
    for (const cv::Point3f &b : randomDotBoardPoints(p))
        model.emplace_back(b.x, b.y);
    // A tilted view: 30 deg about a skew axis, 700 mm away, f 1000 px.
    const cv::Matx33d k(1000, 0, 480, 0, 1000, 360, 0, 0, 1);
    cv::Matx33d r;
    cv::Rodrigues(cv::Vec3d(0.4, -0.3, 2.0), r);
    const cv::Vec3d t(-60, -40, 700);
    std::vector<cv::Point3f> obj;
    for (const cv::Point2f &m : model)
        obj.emplace_back(m.x - 176.5f, m.y - 125.f, 0.f);
    std::vector<cv::Point2f> img;
    cv::Mat rv;
    cv::Rodrigues(cv::Mat(r), rv);
    cv::projectPoints(obj, rv, cv::Mat(t), cv::Mat(k), cv::noArray(), img);
    std::mt19937 rng(3);
    std::normal_distribution<float> noise(0, 0.3f);
    std::vector<cv::Point2f> detected;
    std::vector<int> truth;
    for (size_t i = 0; i < img.size(); ++i) {
        if (i % 7 == 3)
            continue; // 15 % of the dots lost (shadowed, under a projected dot)
        detected.push_back(img[i] + cv::Point2f(noise(rng), noise(rng)));
        truth.push_back(static_cast<int>(i));
    }
    for (int i = 0; i < 10; ++i) { // 10 spurious blobs
        detected.emplace_back(float(100 + 70 * i), float(50 + 60 * (i % 4)));
        truth.push_back(-1);
    }
    std::shuffle(detected.begin(), detected.end(), std::mt19937(5)); // order means nothing
    std::shuffle(truth.begin(), truth.end(), std::mt19937(5));
    double rms = 0;
    const std::vector<int> got = matchRandomDots(detected, model, &rms);
    ASSERT_EQ(got.size(), detected.size());
    int right = 0, wrong = 0;
    for (size_t i = 0; i < got.size(); ++i) {
        if (got[i] < 0)
            continue;
        (got[i] == truth[i] ? right : wrong) += 1;
    }
    EXPECT_EQ(wrong, 0);
    EXPECT_GE(right, 84) << "of the 85 visible dots";
    EXPECT_LT(rms, 0.6);
    // A different random pattern does not match.
    std::vector<cv::Point2f> other;
    for (const cv::Point2f &q : p.projected.points)
        other.emplace_back(q.x * 0.1f, q.y * 0.1f);
    EXPECT_TRUE(matchRandomDots(detected, other).empty());
}

TEST(RandomDotCalibration, SimulatedB4BoardRecoversCameraAndProjector) {
    RandomDotParams files;
    std::string why;
    if (!loadB4(&files, &why))
        GTEST_SKIP() << why;
    const ProcamSimulator sim = b4Simulator(files);
    const RandomDotParams base = b4Params(sim.params(), files);
    const std::vector<Pose> ps = poses(sim, base, 9);
    ASSERT_EQ(ps.size(), 9u);
    std::vector<cv::Mat> frames;
    std::vector<RandomDotParams> params;
    for (const Pose &p : ps) {
        frames.push_back(sim.render(p.rvec, p.tvec, randomDotProjectorImage(p.params)));
        params.push_back(p.params);
    }
    cv::imwrite(std::string(QUADROBOT_BINARY_DIR) + "/procam_randomdots_view.png", frames[4]);
    // Every printed dot of the first view is found where the true camera puts it.
    const RandomDotDetection d = detectRandomDots(frames[0], params[0]);
    ASSERT_TRUE(d.complete()) << d.printed.size() << " printed, " << d.projected.size()
                              << " projected";
    EXPECT_GE(d.printed.size(), 90u);
    std::vector<cv::Point2f> truth;
    cv::projectPoints(randomDotBoardPoints(params[0]), ps[0].rvec, ps[0].tvec,
                      cv::Mat(sim.params().truth.camera.K),
                      cv::Mat(1, 5, CV_64F, const_cast<double *>(sim.params().truth.camera.D.val)),
                      truth);
    double worst = 0;
    for (size_t i = 0; i < d.printed.size(); ++i)
        worst = std::max(worst, double(cv::norm(d.printed[i] - truth[size_t(d.printedIds[i])])));
    EXPECT_LT(worst, 0.7) << "a printed dot matched to the wrong identity or badly centred";

    ProcamCalibration c;
    std::vector<int> used;
    ASSERT_TRUE(calibrateRandomDots(frames, params, &c, &why, &used)) << why;
    EXPECT_EQ(used.size(), frames.size());
    const ProcamCalibration &t = sim.params().truth;
    for (const auto &[got, want, name] : {std::tuple{&c.camera, &t.camera, "camera"},
                                          std::tuple{&c.projector, &t.projector, "projector"}}) {
        EXPECT_LT(rel(got->K(0, 0), want->K(0, 0)), 0.01) << name << " fx " << got->K(0, 0);
        EXPECT_LT(rel(got->K(1, 1), want->K(1, 1)), 0.01) << name << " fy " << got->K(1, 1);
        EXPECT_LT(rel(got->K(0, 2), want->K(0, 2)), 0.01) << name << " cx " << got->K(0, 2);
        EXPECT_LT(rel(got->K(1, 2), want->K(1, 2)), 0.01) << name << " cy " << got->K(1, 2);
    }
    EXPECT_LE(c.cameraRms, 0.5);
    EXPECT_LE(c.projectorRms, 1.0);
    EXPECT_LT(cv::norm(c.T_cp - t.T_cp), 0.02 * cv::norm(t.T_cp)) << cv::Mat(c.T_cp);
    EXPECT_EQ(c.method, "randomdots");
    std::printf("[ synthetic randomdots ] camera f %.1f %.1f c %.1f %.1f (true 1050 1046 485 "
                "362) projector f %.1f %.1f c %.1f %.1f (true 1800 1790 520 700) rms cam %.3f "
                "proj %.3f stereo %.3f px, T %.1f %.1f %.1f mm; view 0: %zu printed, %zu "
                "projected dots matched\n",
                c.camera.K(0, 0), c.camera.K(1, 1), c.camera.K(0, 2), c.camera.K(1, 2),
                c.projector.K(0, 0), c.projector.K(1, 1), c.projector.K(0, 2), c.projector.K(1, 2),
                c.cameraRms, c.projectorRms, c.stereoRms, c.T_cp[0], c.T_cp[1], c.T_cp[2],
                d.printed.size(), d.projected.size());
}

// The command line with Yang's own files (--board-dots / --projected-dots as procamcalib's
// -b / -p): 9 folders, each a board held still for 1 s at 2 fps.
TEST(QuadrobotCalibrate, RandomDotsFromStillRecordingsWithYangsFiles) {
    RandomDotParams files;
    std::string why;
    if (!loadB4(&files, &why))
        GTEST_SKIP() << why;
    const ProcamSimulator sim = b4Simulator(files);
    const RandomDotParams base = b4Params(sim.params(), files);
    const std::vector<Pose> ps = poses(sim, base, 9);
    ASSERT_EQ(ps.size(), 9u);
    const fs::path dir =
        fs::temp_directory_path() / ("quadrobot_cli_randomdots_" + std::to_string(::getpid()));
    std::string captures;
    for (size_t i = 0; i < ps.size(); ++i) {
        const fs::path d = dir / ("view_" + std::to_string(i));
        char origin[96];
        std::snprintf(origin, sizeof origin, "%.4f %.4f %.4f", ps[i].params.projectedOrigin.x,
                      ps[i].params.projectedOrigin.y, ps[i].params.projectedScalePx);
        quadrobot::vision::test::writeStillRecording(
            d, sim.render(ps[i].rvec, ps[i].tvec, randomDotProjectorImage(ps[i].params)), 3,
            origin);
        captures += " " + d.string();
    }
    const fs::path out = dir / "procam.xml";
    const auto r = quadrobot::vision::test::runCalibrate(
        "--method randomdots --captures" + captures + " --board-dots " +
        (kYang / "B4" / "B4Pattern.txt").string() + " --projected-dots " +
        (kYang / "B4" / "B4PatternProjected.txt").string() +
        " --projector 1024x768 --fps 2 --out " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(quadrobot::vision::test::countLines(r.output, "view "), 9) << r.output;
    ProcamCalibration c;
    ASSERT_TRUE(loadCalibration(out.string(), &c, &why)) << why;
    EXPECT_EQ(c.method, "randomdots");
    const ProcamCalibration &t = sim.params().truth;
    EXPECT_LT(rel(c.projector.K(0, 0), t.projector.K(0, 0)), 0.01);
    EXPECT_LT(rel(c.projector.K(1, 2), t.projector.K(1, 2)), 0.01);
    EXPECT_LT(rel(c.camera.K(0, 2), t.camera.K(0, 2)), 0.01);
    EXPECT_LE(c.projectorRms, 1.0);

    const auto missing =
        quadrobot::vision::test::runCalibrate("--method randomdots --captures" + captures +
                                              " --projector 1024x768 --out " + out.string());
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.output.find("--board-dots FILE --projected-dots FILE"), std::string::npos)
        << missing.output;
    fs::remove_all(dir);
}
