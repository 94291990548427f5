// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/camera_simulator.h"

#include "quadrobot/vision/exposure_measure.h"
#include "quadrobot/vision/exposure_stack.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <filesystem>

using namespace quadrobot::vision;

namespace {

double hctOf(CameraSimulator &camera, double shutter, double gainDb) {
    return measureExposure(camera.capture({shutter, gainDb})).hct;
}

} // namespace

TEST(CameraSimulator, EqualSeedsGiveEqualFrames) {
    CameraSimulator a, b;
    CameraSimulator::Params other;
    other.seed = 2;
    CameraSimulator c(other);
    for (auto *cam : {&a, &b, &c})
        cam->setLuminance(250.0);
    const cv::Mat fa = a.capture({0.01, 12.0});
    const cv::Mat fb = b.capture({0.01, 12.0});
    const cv::Mat fc = c.capture({0.01, 12.0});
    EXPECT_EQ(cv::norm(fa, fb, cv::NORM_L1), 0.0);
    EXPECT_GT(cv::norm(fa, fc, cv::NORM_L1), 0.0);
}

TEST(CameraSimulator, CoveredLensIsBlackAndOverexposureIsWhite) {
    CameraSimulator camera;
    camera.setLuminance(0.0);
    EXPECT_LT(hctOf(camera, 0.1, 24.0), 3.0); // read noise only, clipped at 0
    camera.setLuminance(4000.0);
    EXPECT_EQ(hctOf(camera, 0.1, 24.0), 255.0);
}

// Thesis figs. 5.8-5.10: H_ct linear in shutter, slope set by luminance x aperture x gain.
class CameraSimulatorSlope : public ::testing::Test {
protected:
    static double hctAt(double luminance, double fNumber, double shutter, double gainDb) {
        CameraSimulator::Params p;
        p.fNumber = fNumber;
        p.noise = false;
        p.shutterStep = 0.0;
        CameraSimulator camera(p);
        camera.setLuminance(luminance);
        return hctOf(camera, shutter, gainDb);
    }
};

TEST_F(CameraSimulatorSlope, IsLinearInShutterBelowClipping) {
    const double h3 = hctAt(600.0, 4.0, 3e-3, 0.0);
    const double h6 = hctAt(600.0, 4.0, 6e-3, 0.0);
    ASSERT_GT(h3, 20.0);
    EXPECT_NEAR(h6 / h3, 2.0, 0.03); // 8-bit rounding of ~25-level pixels: < 1.5 %
    // ... and bends over at the top: doubling from half-scale gains far less than 2x.
    const double h24 = hctAt(600.0, 4.0, 24e-3, 0.0);
    const double h48 = hctAt(600.0, 4.0, 48e-3, 0.0);
    EXPECT_LT(h48 / h24, 1.5);
}

TEST_F(CameraSimulatorSlope, LuminanceApertureAndGainActOnlyThroughTheirProduct) {
    // Thesis 5.4.1: aperture and gain are "increasing the amount of light".
    const double base = hctAt(600.0, 4.0, 6e-3, 0.0);
    ASSERT_GT(base, 30.0);
    EXPECT_NEAR(hctAt(1200.0, 4.0, 3e-3, 0.0), base, 0.01 * base);
    EXPECT_NEAR(hctAt(600.0, 2.0, 1.5e-3, 0.0), base, 0.01 * base); // area goes as 1/N^2
    EXPECT_NEAR(hctAt(600.0, 4.0, 6e-3 / std::pow(10.0, 12.0 / 20.0), 12.0), base, 0.01 * base);
    EXPECT_NEAR(hctAt(600.0, 4.0, 12e-3, 0.0), 2.0 * base, 0.02 * base);
}

TEST(CameraSimulator, NoiseGrowsWithGainAtEqualBrightness) {
    CameraSimulator camera;
    camera.setLuminance(250.0);
    // Same output level (equal shutter x gain), once at 0 dB and once at 24 dB.
    const double g24 = std::pow(10.0, 24.0 / 20.0);
    const cv::Mat a = camera.capture({8e-3, 0.0});
    const cv::Mat b = camera.capture({8e-3 / g24, 24.0});
    const cv::Mat a2 = camera.capture({8e-3, 0.0});
    const cv::Mat b2 = camera.capture({8e-3 / g24, 24.0});
    cv::Mat da, db;
    cv::absdiff(a, a2, da); // frame-to-frame difference isolates the noise from the chart
    cv::absdiff(b, b2, db);
    EXPECT_NEAR(measureExposure(a).hct, measureExposure(b).hct, 1.0);
    EXPECT_GT(cv::mean(db)[0], 2.5 * cv::mean(da)[0]);
}

TEST(CameraSimulator, QuantisesShutterToItsResolution) {
    CameraSimulator camera;
    EXPECT_DOUBLE_EQ(camera.quantise({12.3456e-3, 3.0}).shutter, 12.346e-3);
    EXPECT_DOUBLE_EQ(camera.quantise({12.3456e-3, 3.0}).gainDb, 3.0);
}

// Real data: Debevec & Malik's Memorial Church stack (16 film frames, 32 s ... 1/1024 s).
class MemorialStack : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        const std::string folder = std::string(QUADROBOT_SHARED_DATA_DIR) + "/exposure/memorial";
        if (!std::filesystem::exists(folder + "/image_list.txt"))
            return;
        s_stack = new std::vector<BracketedFrame>(loadBracketedStack(folder));
        s_mask = new cv::Mat(stackValidMask(*s_stack));
    }
    static void TearDownTestSuite() {
        delete s_stack;
        delete s_mask;
        s_stack = nullptr;
        s_mask = nullptr;
    }
    void SetUp() override {
        if (s_stack == nullptr)
            GTEST_SKIP() << "Memorial stack not found under " << QUADROBOT_SHARED_DATA_DIR;
    }
    static std::vector<BracketedFrame> *s_stack;
    static cv::Mat *s_mask;
};
std::vector<BracketedFrame> *MemorialStack::s_stack = nullptr;
cv::Mat *MemorialStack::s_mask = nullptr;

TEST_F(MemorialStack, LoadsSixteenFramesOneStopApart) {
    ASSERT_EQ(s_stack->size(), 16u);
    EXPECT_DOUBLE_EQ(s_stack->front().shutter, 32.0);
    for (size_t i = 1; i < s_stack->size(); ++i)
        EXPECT_DOUBLE_EQ((*s_stack)[i - 1].shutter / (*s_stack)[i].shutter, 2.0);
    // The blue border is excluded but most of the 512 x 768 frame is valid.
    EXPECT_GT(cv::countNonZero(*s_mask), 512 * 768 * 8 / 10);
}

// Leave-one-out: the radiance map and response are recovered from the other 15 frames, then
// the simulator renders the held-out frame at its shutter time; its H_ct (under the valid
// mask) must match the real frame's.
TEST_F(MemorialStack, SimulatorPredictsHeldOutFramesHct) {
    for (int k = 0; k < static_cast<int>(s_stack->size()); ++k) {
        const RadianceEstimate estimate = estimateRadiance(*s_stack, k);
        CameraSimulator::Params p;
        p.shutterStep = 0.0;
        p.noise = false;
        CameraSimulator camera(p);
        camera.setRadianceMap(estimate.radiance, 1.0, estimate.inverseResponse);
        const BracketedFrame &frame = (*s_stack)[static_cast<size_t>(k)];
        const double simulated = measureExposure(camera.capture({frame.shutter, 0.0}), *s_mask).hct;
        const double real = measureExposure(frame.image, *s_mask).hct;
        // Tolerance: the 14 interior frames are interpolated by the other 15 and agree to
        // 3.7 levels (max measured), the film scans being hand-registered (their blue
        // borders show shifts of several pixels) and the response fitted to 70 samples; 4
        // levels is that plus rounding. The first and last frames are extrapolations (no
        // remaining frame is as bright or as dark) and agree to 8.8 levels; allow 10.
        const bool end = k == 0 || k + 1 == static_cast<int>(s_stack->size());
        EXPECT_NEAR(simulated, real, end ? 10.0 : 4.0)
            << frame.file << " at " << frame.shutter << " s";
    }
}
