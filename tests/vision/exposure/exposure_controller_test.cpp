// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/exposure_controller.h"

#include "quadrobot/vision/camera_simulator.h"
#include "quadrobot/vision/exposure_experiment.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <cmath>
#include <memory>
#include <string>
#include <tuple>

using namespace quadrobot::vision;

namespace {

constexpr double kTarget = 66.7;       // thesis 5.4.3
constexpr double kBand = 0.05 * 255.0; // +-5 % of full scale
constexpr double kBright = 4000.0;     // cd/m², the scenes of exposure_sim / docs/exposure.md
constexpr double kMedium = 250.0;
constexpr double kDark = 25.0;

FrameStats frame(double t, double hct, ExposureSettings applied, double clippedHigh = 0.0,
                 double clippedLow = 0.0) {
    FrameStats f;
    f.timestamp = t;
    f.hct = hct;
    f.applied = applied;
    f.clippedHigh = clippedHigh;
    f.clippedLow = clippedLow;
    return f;
}

CascadeExposureController::Params cascadeParams() {
    CascadeExposureController::Params p;
    p.target = kTarget;
    return p;
}

double exposureOf(const ExposureSettings &s) {
    return s.shutter * dbToLinear(s.gainDb);
}

struct StepCase {
    std::string name;
    double before;
    double after;
};

ExposureScenario makeScenario(const StepCase &step) {
    ExposureScenario scenario = step.before == 0.0
                                    ? ExposureScenario::lensCap(step.after)
                                    : ExposureScenario{step.name, step.before, step.after};
    // The cascade settles (or, under the cap, reaches its limits: 3 EV per frame) within
    // 1 s; the long default pre-rolls exist for the single loop and only slow the suite.
    scenario.preroll = 5.0;
    return scenario;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Gain scheduling (thesis eq. 4.11): the shutter loop gets slower as the gain grows.

class GainScheduling : public ::testing::TestWithParam<ShutterScheduling> {};

TEST_P(GainScheduling, ShutterLoopGainFallsMonotonicallyAsGainRises) {
    CascadeExposureController::Params p = cascadeParams();
    p.scheduling = GetParam();
    CascadeExposureController controller(p);
    controller.configure({}, {0.01, 0.0});
    const double exposure = 0.01; // same H_ct and same shutter x gain: only the split changes
    double previous = std::numeric_limits<double>::infinity();
    for (double db = 0.0; db <= 24.0; db += 1.0) {
        const double gain = dbToLinear(db);
        const double k = controller.scheduledShutterGain(100.0, exposure / gain, gain);
        EXPECT_GT(k, 0.0);
        EXPECT_LT(k, previous) << "at " << db << " dB";
        previous = k;
    }
}

INSTANTIATE_TEST_SUITE_P(BothSchedules, GainScheduling,
                         ::testing::Values(ShutterScheduling::Gain, ShutterScheduling::Slope),
                         [](const auto &param) {
                             return param.param == ShutterScheduling::Gain ? "Eq411ConstantKgs"
                                                                           : "Eq411SlopeKgs";
                         });

TEST(GainScheduling, SlopeScheduleAlsoFallsAsTheSceneBrightens) {
    // Thesis 5.4.1: brighter scene -> steeper H_ct curve -> smaller controller gain.
    CascadeExposureController controller(cascadeParams());
    controller.configure({}, {0.01, 0.0});
    // Same H_ct reached with 4x less shutter means a 4x brighter scene.
    EXPECT_NEAR(controller.scheduledShutterGain(100.0, 0.0025, 1.0) /
                    controller.scheduledShutterGain(100.0, 0.01, 1.0),
                0.25, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Limits, anti-windup, derivative on measurement, frame-rate independence.

class AnyController : public ::testing::TestWithParam<std::string> {
protected:
    std::unique_ptr<ExposureController> make() const {
        if (GetParam() == "cascade")
            return std::make_unique<CascadeExposureController>(cascadeParams());
        if (GetParam() == "single")
            return std::make_unique<SingleLoopExposureController>();
        return std::make_unique<CameraAutoModeModel>();
    }
};

TEST_P(AnyController, NeverLeavesItsLimits) {
    const ExposureLimits limits{50e-6, 0.03, 2.0, 18.0};
    auto controller = make();
    controller->configure(limits, {1e-3, 6.0});
    cv::RNG rng(7);
    ExposureSettings settings{1e-3, 6.0};
    for (int k = 0; k < 2000; ++k) {
        // Adversarial measurements: anything from black to clipped, in bursts.
        const double hct = (k / 50) % 2 == 0 ? rng.uniform(0.0, 255.0) : (k % 3 == 0 ? 0 : 255);
        settings = controller->process(
            frame(0.15 * k, hct, settings, hct >= 255 ? 1.0 : 0.0, hct <= 0 ? 1.0 : 0.0));
        ASSERT_GE(settings.shutter, limits.minShutter) << k;
        ASSERT_LE(settings.shutter, limits.maxShutter) << k;
        ASSERT_GE(settings.gainDb, limits.minGainDb) << k;
        ASSERT_LE(settings.gainDb, limits.maxGainDb) << k;
    }
}

TEST_P(AnyController, LeavesTheUpperLimitAtOnceAfterALongStayThere) {
    // Anti-windup: 300 s under the lens cap pins the controller at its maximum; the first
    // over-exposed frames must move it down without first unwinding anything.
    const ExposureLimits limits;
    auto controller = make();
    controller->configure(limits, {1e-3, 0.0});
    ExposureSettings settings{1e-3, 0.0};
    for (int k = 0; k < 2000; ++k)
        settings = controller->process(frame(0.15 * k, 0.0, settings, 0.0, 1.0));
    EXPECT_DOUBLE_EQ(exposureOf(settings), limits.maxShutter * dbToLinear(limits.maxGainDb));
    const double pinned = exposureOf(settings);
    // Allow the auto-mode model its documented pipeline delay; the others react at once.
    const int allowed = GetParam() == "auto" ? 2 : 1;
    for (int k = 0; k < allowed; ++k)
        settings = controller->process(frame(300.0 + 0.15 * k, 255.0, settings, 1.0, 0.0));
    EXPECT_LT(exposureOf(settings), pinned);
}

INSTANTIATE_TEST_SUITE_P(All, AnyController, ::testing::Values("cascade", "single", "auto"));

TEST(CascadeExposureController, DerivativeActsOnTheMeasurementNotTheError) {
    // With the measurement constant, a change of H_target must not kick the derivative term:
    // a controller with k_d > 0 then moves exactly like one with k_d = 0.
    CascadeExposureController::Params withD = cascadeParams();
    withD.shutter = {0.0, 3.0, 0.05};
    CascadeExposureController::Params withoutD = withD;
    withoutD.shutter.kd = 0.0;
    CascadeExposureController a(withD), b(withoutD);
    const ExposureSettings start{5e-3, 0.0};
    a.configure({}, start);
    b.configure({}, start);
    for (int k = 0; k < 6; ++k) {
        if (k == 3) {
            a.setTarget(100.0);
            b.setTarget(100.0);
        }
        const ExposureSettings sa = a.process(frame(0.15 * k, 80.0, start));
        const ExposureSettings sb = b.process(frame(0.15 * k, 80.0, start));
        EXPECT_DOUBLE_EQ(sa.shutter, sb.shutter) << k;
        EXPECT_DOUBLE_EQ(sa.gainDb, sb.gainDb) << k;
    }
    // ... while a changing measurement does reach it.
    const ExposureSettings sa = a.process(frame(1.0, 120.0, start));
    const ExposureSettings sb = b.process(frame(1.0, 120.0, start));
    EXPECT_NE(sa.shutter, sb.shutter);
}

TEST(CascadeExposureController, IntegralActionScalesWithTheFramePeriod) {
    // k_i is per second: the same error for half the time moves the shutter half as far.
    CascadeExposureController::Params p = cascadeParams();
    const ExposureSettings start{5e-3, 0.0};
    CascadeExposureController slow(p), fast(p);
    slow.configure({}, start);
    fast.configure({}, start);
    slow.process(frame(0.0, kTarget, start));
    fast.process(frame(0.0, kTarget, start));
    const double slowStep = start.shutter - slow.process(frame(0.15, 80.0, start)).shutter;
    const double fastStep = start.shutter - fast.process(frame(0.075, 80.0, start)).shutter;
    ASSERT_GT(slowStep, 0.0);
    EXPECT_NEAR(fastStep / slowStep, 0.5, 1e-9);
}

TEST(CascadeExposureController, CensoredFrameTakesTheFullProvablySafeStep) {
    // All pixels clipped: H_ct = 255 proves only that the unclipped mean is >= 255, so
    // H_target / 255 is the largest safe step, taken in full at any frame rate.
    CascadeExposureController controller(cascadeParams());
    const ExposureSettings start{0.1, 0.0};
    controller.configure({}, start);
    const ExposureSettings next = controller.process(frame(0.0, 255.0, start, 1.0));
    EXPECT_NEAR(exposureOf(next) / exposureOf(start), kTarget / 255.0, 1e-9);
}

TEST(CascadeExposureController, GainTakesOverSoTheShutterReturnsToItsTarget) {
    // Dark scene: the inner loop (eqs. 4.9-4.10) raises the gain until u_ss = T_ss.
    CascadeExposureController controller(cascadeParams());
    CameraSimulator camera;
    const auto samples =
        runScenario(controller, camera, makeScenario({"dark", kDark, kDark}), 6.66, {});
    const ExposureSample &last = samples.back();
    EXPECT_NEAR(last.shutter, controller.params().shutterTarget,
                0.05 * controller.params().shutterTarget);
    EXPECT_GT(last.gainDb, 6.0);
    // Bright scene: below T_ss with gain at its minimum (no noise bought for nothing).
    const auto bright =
        runScenario(controller, camera, makeScenario({"bright", kBright, kBright}), 6.66, {});
    EXPECT_DOUBLE_EQ(bright.back().gainDb, 0.0);
    EXPECT_LT(bright.back().shutter, controller.params().shutterTarget);
}

// ---------------------------------------------------------------------------------------------
// Step responses against the simulator: issue 9's targets, one tuning for every scene.

class CascadeStepResponse : public ::testing::TestWithParam<std::tuple<StepCase, double /*fps*/>> {
};

TEST_P(CascadeStepResponse, SettlesWithinOneSecondWithoutOvershootOrRipple) {
    const auto &[step, fps] = GetParam();
    CascadeExposureController controller(cascadeParams());
    CameraSimulator camera; // seeded: the run is reproducible
    const ExposureScenario scenario = makeScenario(step);
    const auto samples = runScenario(controller, camera, scenario, fps, {});
    const StepMetrics m = analyseStep(samples, scenario.stepTime, kTarget);
    ASSERT_TRUE(m.settled);
    EXPECT_LE(m.settleTime, 1.0);
    EXPECT_LE(m.overshoot, kBand); // 5 % of full scale
    EXPECT_LE(m.peakToPeak, 2.0);
    EXPECT_NEAR(m.finalHct, kTarget, 1.0);
}

const StepCase kSteps[] = {
    {"LensCapBright", 0.0, kBright},      {"LensCapMedium", 0.0, kMedium},
    {"LensCapDark", 0.0, kDark},          {"UpBright", kBright / 4, kBright},
    {"UpMedium", kMedium / 4, kMedium},   {"UpDark", kDark / 4, kDark},
    {"DownBright", kBright * 4, kBright}, {"DownMedium", kMedium * 4, kMedium},
    {"DownDark", kDark * 4, kDark},
};

INSTANTIATE_TEST_SUITE_P(ScenesAndRates, CascadeStepResponse,
                         ::testing::Combine(::testing::ValuesIn(kSteps),
                                            ::testing::Values(6.66, 15.0, 30.0)),
                         [](const auto &param) {
                             const double fps = std::get<1>(param.param);
                             return std::get<0>(param.param).name + "At" +
                                    std::to_string(static_cast<int>(fps)) + "Hz";
                         });

TEST(CascadeStepResponse, SettleTimeInSecondsBarelyDependsOnTheFrameRate) {
    // Frame-rate independence: gains in continuous-time units give the same closed-loop
    // time constant; only the frame grid (one period) separates the settle times.
    double settle[3];
    const double rates[3] = {6.66, 15.0, 30.0};
    for (int i = 0; i < 3; ++i) {
        CascadeExposureController controller(cascadeParams());
        CameraSimulator camera;
        const ExposureScenario scenario = makeScenario({"up", kMedium / 4, kMedium});
        const auto m = analyseStep(runScenario(controller, camera, scenario, rates[i], {}),
                                   scenario.stepTime, kTarget);
        ASSERT_TRUE(m.settled);
        settle[i] = m.settleTime;
    }
    EXPECT_NEAR(settle[1], settle[0], 1.0 / 6.66 + 1e-9);
    EXPECT_NEAR(settle[2], settle[0], 1.0 / 6.66 + 1e-9);
}

class CascadeWithSensorLatency : public ::testing::TestWithParam<std::tuple<StepCase, int>> {};

TEST_P(CascadeWithSensorLatency, StaysStableWithoutOvershoot) {
    // The controller works from each frame's own settings (metadata), so settings still in
    // the sensor pipeline are not corrected twice: more latency slows it (a clipped frame
    // proves a safe step only once per round trip) but does not make it overshoot.
    const auto &[step, latency] = GetParam();
    CascadeExposureController controller(cascadeParams());
    CameraSimulator camera;
    ExposureScenario scenario = makeScenario(step);
    scenario.sensorLatency = latency;
    const StepMetrics m =
        analyseStep(runScenario(controller, camera, scenario, 6.66, {}), 0.75, kTarget);
    ASSERT_TRUE(m.settled);
    EXPECT_LE(m.settleTime, 1.0 * latency);
    EXPECT_LE(m.overshoot, kBand);
    EXPECT_LE(m.peakToPeak, 2.0);
}

INSTANTIATE_TEST_SUITE_P(TwoAndThreeFrames, CascadeWithSensorLatency,
                         ::testing::Combine(::testing::ValuesIn(kSteps), ::testing::Values(2, 3)),
                         [](const auto &param) {
                             return std::get<0>(param.param).name + "Latency" +
                                    std::to_string(std::get<1>(param.param));
                         });

TEST(CascadeStepResponse, RippleStaysWithinTwoLevelsAtFullGainOnASmallRegion) {
    // 40 x 30 pixels at 24 dB: sensor noise on H_ct is ~0.3 levels rms here; the loop
    // (k_i T = 1) raises it by at most sqrt(2), so the peak-to-peak stays under 2 levels.
    CameraSimulator::Params small;
    small.width = 40;
    small.height = 30;
    CameraSimulator camera(small);
    CascadeExposureController controller(cascadeParams());
    ExposureScenario scenario = makeScenario({"dim", 2.0, 8.0});
    scenario.duration = 20.0;
    const auto samples = runScenario(controller, camera, scenario, 6.66, {});
    const StepMetrics m = analyseStep(samples, 0.75, kTarget, kBand, 15.0);
    EXPECT_DOUBLE_EQ(samples.back().gainDb, 24.0);
    EXPECT_LE(m.peakToPeak, 2.0);
    EXPECT_LE(m.settleTime, 1.0);
}

TEST(LensCapExperiment, CascadeBeatsTheAutoModeModelAndTheSingleLoop) {
    // Thesis 5.4.3 / fig. 5.11 in simulation: the auto-mode model is calibrated to the
    // measured 3.45 s; the single loop (no scheduling) cannot leave saturation in 8 s.
    const ExposureScenario scenario = ExposureScenario::lensCap(kBright);
    CameraSimulator camera;
    CascadeExposureController cascade(cascadeParams());
    CameraAutoModeModel::Params ap;
    ap.target = kTarget;
    CameraAutoModeModel autoMode(ap);
    SingleLoopExposureController::Params sp;
    sp.target = kTarget;
    SingleLoopExposureController single(sp);
    const auto mc = analyseStep(runScenario(cascade, camera, scenario, 6.66, {}), 0.75, kTarget);
    const auto ma = analyseStep(runScenario(autoMode, camera, scenario, 6.66, {}), 0.75, kTarget);
    const auto ms = analyseStep(runScenario(single, camera, scenario, 6.66, {}), 0.75, kTarget);
    ASSERT_TRUE(mc.settled);
    ASSERT_TRUE(ma.settled);
    EXPECT_NEAR(ma.settleTime, 3.45, 0.15 + 1e-9); // the calibration holds (one frame)
    EXPECT_GT(ma.overshoot, 0.0);                  // and overshoots like fig. 5.11's blue
    EXPECT_LT(mc.settleTime, ma.settleTime / 3.0);
    EXPECT_FALSE(ms.settled);
}

TEST(LensCapExperiment, ParametersAreAtTheirMaximumUnderTheCap) {
    // Thesis 5.4.2 step 3, for every controller.
    const ExposureLimits limits;
    const ExposureScenario scenario = ExposureScenario::lensCap(kBright);
    CameraSimulator camera;
    CascadeExposureController cascade(cascadeParams());
    SingleLoopExposureController single;
    CameraAutoModeModel autoMode;
    for (ExposureController *c :
         std::initializer_list<ExposureController *>{&cascade, &single, &autoMode}) {
        const auto samples = runScenario(*c, camera, scenario, 6.66, limits);
        EXPECT_DOUBLE_EQ(samples.front().shutter, limits.maxShutter);
        EXPECT_DOUBLE_EQ(samples.front().gainDb, limits.maxGainDb);
        EXPECT_LT(samples.front().hct, 3.0);
    }
}
