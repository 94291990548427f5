// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/v4l2_camera.h"

#include "quadrobot/vision/exposure_camera.h"
#include "quadrobot/vision/exposure_measure.h"

#include <gtest/gtest.h>
#include <linux/videodev2.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

using namespace quadrobot::vision;

namespace {

// A UVC-like control set: exposure_absolute 1..5000 (100 µs .. 0.5 s), gain 0..255.
const V4l2ControlRange kExposureRange{1, 5000, 1, 156};
const V4l2ControlRange kGainRange{0, 255, 1, 0};

class FakeControlDevice final : public V4l2ControlDevice {
public:
    std::map<std::uint32_t, V4l2ControlRange> ranges{{V4L2_CID_EXPOSURE_ABSOLUTE, kExposureRange},
                                                     {V4L2_CID_GAIN, kGainRange},
                                                     {V4L2_CID_EXPOSURE_AUTO, {0, 3, 1, 3}},
                                                     {V4L2_CID_AUTOGAIN, {0, 1, 1, 1}}};
    std::map<std::uint32_t, std::int32_t> values{{V4L2_CID_EXPOSURE_AUTO, 3},
                                                 {V4L2_CID_AUTOGAIN, 1},
                                                 {V4L2_CID_EXPOSURE_ABSOLUTE, 156},
                                                 {V4L2_CID_GAIN, 0}};
    std::vector<V4l2Control> log; // every VIDIOC_S_CTRL in order
    std::optional<V4l2ControlRange> query(std::uint32_t id) override {
        const auto it = ranges.find(id);
        return it == ranges.end() ? std::nullopt : std::optional(it->second);
    }
    bool set(std::uint32_t id, std::int32_t value) override {
        log.push_back({id, value});
        const auto it = ranges.find(id);
        if (it == ranges.end() || value < it->second.minimum || value > it->second.maximum)
            return false;
        values[id] = value;
        return true;
    }
    std::optional<std::int32_t> get(std::uint32_t id) override {
        const auto it = values.find(id);
        return it == values.end() ? std::nullopt : std::optional(it->second);
    }
};

} // namespace

TEST(V4l2ExposureMapping, ExposureAbsoluteIsInHundredMicrosecondUnits) {
    const V4l2ExposureMapping mapping(kExposureRange, kGainRange, {});
    const auto controls = mapping.toControls({12.34e-3, 0.0});
    ASSERT_EQ(controls.size(), 2u);
    EXPECT_EQ(controls[0], (V4l2Control{V4L2_CID_EXPOSURE_ABSOLUTE, 123}));
    EXPECT_DOUBLE_EQ(mapping.fromControls(123, 0).shutter, 12.3e-3);
}

TEST(V4l2ExposureMapping, ClampsToTheAdvertisedRangeAndStep) {
    const V4l2ExposureMapping mapping({2, 1000, 4, 2}, kGainRange, {});
    EXPECT_EQ(mapping.toControls({1e-6, 0.0})[0].value, 2);    // below range
    EXPECT_EQ(mapping.toControls({10.0, 0.0})[0].value, 998);  // above: last on-grid value
    EXPECT_EQ(mapping.toControls({1.1e-3, 0.0})[0].value, 10); // 11 units -> grid 2+4n
}

TEST(V4l2ExposureMapping, GainIsLinearInDecibelsOverTheControlRange) {
    const V4l2ExposureMapping mapping(kExposureRange, {0, 100, 1, 0}, {0.0, 24.0});
    EXPECT_EQ(mapping.toControls({1e-3, 0.0})[1], (V4l2Control{V4L2_CID_GAIN, 0}));
    EXPECT_EQ(mapping.toControls({1e-3, 12.0})[1].value, 50);
    EXPECT_EQ(mapping.toControls({1e-3, 24.0})[1].value, 100);
    EXPECT_EQ(mapping.toControls({1e-3, 40.0})[1].value, 100);
    EXPECT_DOUBLE_EQ(mapping.fromControls(10, 25).gainDb, 6.0);
}

TEST(V4l2ExposureMapping, LimitsFollowTheControlRanges) {
    const V4l2ExposureMapping mapping({0, 5000, 1, 0}, kGainRange, {0.0, 18.0});
    const ExposureLimits limits = mapping.limits();
    EXPECT_DOUBLE_EQ(limits.minShutter, 100e-6); // 0 would mean no exposure at all
    EXPECT_DOUBLE_EQ(limits.maxShutter, 0.5);
    EXPECT_DOUBLE_EQ(limits.maxGainDb, 18.0);
}

TEST(V4l2ExposureMapping, ManualModeSwitchesBothAutoModesOff) {
    const auto controls = V4l2ExposureMapping::manualModeControls();
    EXPECT_NE(std::find(controls.begin(), controls.end(),
                        V4l2Control{V4L2_CID_EXPOSURE_AUTO, V4L2_EXPOSURE_MANUAL}),
              controls.end());
    EXPECT_NE(std::find(controls.begin(), controls.end(), V4l2Control{V4L2_CID_AUTOGAIN, 0}),
              controls.end());
}

TEST(V4l2Camera, SwitchesAutoModesOffBeforeAnythingElse) {
    auto device = std::make_unique<FakeControlDevice>();
    FakeControlDevice *fake = device.get();
    V4l2Camera camera(std::move(device), nullptr, {0.0, 24.0});
    ASSERT_GE(fake->log.size(), 2u);
    EXPECT_EQ(fake->log[0], (V4l2Control{V4L2_CID_EXPOSURE_AUTO, V4L2_EXPOSURE_MANUAL}));
    EXPECT_EQ(fake->log[1], (V4l2Control{V4L2_CID_AUTOGAIN, 0}));
    EXPECT_DOUBLE_EQ(camera.current().shutter, 15.6e-3); // read back from the device
}

TEST(V4l2Camera, AppliesSettingsThroughTheControlsAndReportsWhatTheDeviceHolds) {
    auto device = std::make_unique<FakeControlDevice>();
    FakeControlDevice *fake = device.get();
    V4l2Camera camera(std::move(device), nullptr, {0.0, 24.0});
    const ExposureSettings applied = camera.apply({20.04e-3, 12.0});
    EXPECT_EQ(fake->values[V4L2_CID_EXPOSURE_ABSOLUTE], 200);
    EXPECT_EQ(fake->values[V4L2_CID_GAIN], 128); // 127.5 rounds half away from zero
    EXPECT_DOUBLE_EQ(applied.shutter, 20.0e-3);  // quantised to 100 µs
    EXPECT_NEAR(applied.gainDb, 12.0, 24.0 / 255.0);
    EXPECT_EQ(camera.current().shutter, applied.shutter);
}

TEST(V4l2Camera, RefusesADeviceWithoutExposureControl) {
    auto device = std::make_unique<FakeControlDevice>();
    device->ranges.erase(V4L2_CID_EXPOSURE_ABSOLUTE);
    EXPECT_THROW(V4l2Camera(std::move(device), nullptr), std::runtime_error);
}

TEST(V4l2Camera, ToleratesAMissingAutoGainControl) {
    auto device = std::make_unique<FakeControlDevice>();
    device->ranges.erase(V4L2_CID_AUTOGAIN);
    device->values.erase(V4L2_CID_AUTOGAIN);
    EXPECT_NO_THROW(V4l2Camera(std::move(device), nullptr));
}

TEST(V4l2Camera, RealDeviceTakesManualSettings) {
    std::string path;
    for (int i = 0; i < 64 && path.empty(); ++i) {
        const std::string candidate = "/dev/video" + std::to_string(i);
        if (std::filesystem::exists(candidate))
            path = candidate;
    }
    if (path.empty())
        GTEST_SKIP() << "no /dev/video* camera present: real V4L2 control test skipped";
    std::unique_ptr<V4l2Camera> camera;
    try {
        camera = V4l2Camera::open(path);
    } catch (const std::exception &e) {
        GTEST_SKIP() << path
                     << " is not a usable capture device with exposure controls: " << e.what();
    }
    const ExposureLimits limits = camera->limits();
    const double shutter = std::clamp(10e-3, limits.minShutter, limits.maxShutter);
    const ExposureSettings applied = camera->apply({shutter, limits.minGainDb});
    EXPECT_NEAR(applied.shutter, shutter, V4l2ExposureMapping::kExposureUnit);
    cv::Mat frame;
    double t = 0.0;
    EXPECT_TRUE(camera->grab(frame, t));
    EXPECT_FALSE(frame.empty());
}

// The stereo wrapper (thesis 5.4.3) against two simulated cameras.
TEST(StereoCameraPair, BothCamerasGetIdenticalSettings) {
    CameraSimulator::Params fine;
    fine.shutterStep = 1e-6;
    CameraSimulator::Params coarse;
    coarse.shutterStep = 100e-6; // a V4L2-like grid on the right camera
    CameraSimulator leftSim(fine), rightSim(coarse);
    SimulatedCamera left(leftSim, 6.66, {10e-6, 0.1, 0.0, 24.0});
    SimulatedCamera right(rightSim, 6.66, {100e-6, 0.05, 0.0, 18.0});
    StereoCameraPair pair(left, right);
    const ExposureLimits l = pair.limits();
    EXPECT_DOUBLE_EQ(l.minShutter, 100e-6);
    EXPECT_DOUBLE_EQ(l.maxShutter, 0.05);
    EXPECT_DOUBLE_EQ(l.maxGainDb, 18.0);
    for (double shutter : {1.234e-3, 7.77e-3, 0.2, 1e-6}) {
        const ExposureSettings s = pair.apply({shutter, 20.0});
        EXPECT_DOUBLE_EQ(left.current().shutter, right.current().shutter) << shutter;
        EXPECT_DOUBLE_EQ(left.current().gainDb, right.current().gainDb) << shutter;
        EXPECT_DOUBLE_EQ(s.shutter, left.current().shutter);
        EXPECT_LE(s.gainDb, 18.0);
    }
}

TEST(StereoCameraPair, OneControllerSettlesBothImages) {
    CameraSimulator::Params lp, rp;
    lp.seed = 1;
    rp.seed = 2;
    CameraSimulator leftSim(lp), rightSim(rp);
    leftSim.setLuminance(250.0);
    rightSim.setLuminance(250.0);
    SimulatedCamera left(leftSim, 6.66), right(rightSim, 6.66);
    StereoCameraPair pair(left, right);
    CascadeExposureController::Params cp;
    cp.target = 100.0;
    CascadeExposureController controller(cp);
    ExposureLoop loop(pair, controller);
    double hct = 0.0;
    for (int k = 0; k < 20; ++k)
        ASSERT_TRUE(loop.step(nullptr, &hct));
    EXPECT_NEAR(hct, 100.0, 2.0);
    cv::Mat l, r;
    double t = 0.0;
    ASSERT_TRUE(pair.grabPair(l, r, t));
    EXPECT_NEAR(cv::mean(l)[0], cv::mean(r)[0], 1.0); // same exposure, different noise
}

TEST(ExposureLoop, MeasuresUnderTheMask) {
    // Half the chart is masked out; the loop must expose the other half to the target.
    CameraSimulator sim;
    sim.setLuminance(250.0);
    SimulatedCamera camera(sim, 6.66);
    cv::Mat mask(sim.params().height, sim.params().width, CV_8UC1, cv::Scalar(0));
    mask(cv::Rect(0, 0, sim.params().width / 2, sim.params().height)).setTo(255);
    CascadeExposureController::Params cp;
    cp.target = 90.0;
    CascadeExposureController controller(cp);
    ExposureLoop loop(camera, controller, mask);
    double hct = 0.0;
    for (int k = 0; k < 20; ++k)
        ASSERT_TRUE(loop.step(nullptr, &hct));
    EXPECT_NEAR(hct, 90.0, 2.0);
    cv::Mat frame;
    double t = 0.0;
    ASSERT_TRUE(camera.grab(frame, t));
    EXPECT_NEAR(measureExposure(frame, mask).hct, 90.0, 2.0);
    cv::Mat rest;
    cv::bitwise_not(mask, rest);
    EXPECT_GT(std::abs(measureExposure(frame, rest).hct - 90.0), 3.0); // the other half differs
}
