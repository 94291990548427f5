// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/vision/camera_simulator.h"
#include "quadrobot/vision/exposure_controller.h"

#include <opencv2/core.hpp>

namespace quadrobot::vision {

/// A camera an exposure loop can drive: a V4L2 device, the simulator, or a stereo pair.
class ExposureCamera {
public:
    virtual ~ExposureCamera() = default;
    /// Shutter and gain range of the device.
    virtual ExposureLimits limits() const = 0;
    /// Sets shutter and gain; returns what the device will really use (quantised, clamped).
    virtual ExposureSettings apply(const ExposureSettings &settings) = 0;
    /// Settings of the next frame grab() returns.
    virtual ExposureSettings current() const = 0;
    /// Next frame (CV_8UC1 or CV_8UC3) and its capture time in seconds; false on failure.
    virtual bool grab(cv::Mat &frame, double &timestamp) = 0;
};

/// The CameraSimulator behind the ExposureCamera interface, at a fixed frame rate.
class SimulatedCamera final : public ExposureCamera {
public:
    SimulatedCamera(CameraSimulator &simulator, double fps, const ExposureLimits &limits = {});
    ExposureLimits limits() const override { return m_limits; }
    ExposureSettings apply(const ExposureSettings &settings) override;
    ExposureSettings current() const override { return m_settings; }
    bool grab(cv::Mat &frame, double &timestamp) override;

private:
    CameraSimulator &m_simulator;
    double m_period;
    ExposureLimits m_limits;
    ExposureSettings m_settings;
    long m_frame = 0;
};

/// Two cameras of a stereo rig driven as one (thesis 5.4.3): settings are computed once and
/// applied to both, so both images are exposed identically for stereo matching. The limits
/// are the intersection of both; the right camera gets exactly what the left one applied.
class StereoCameraPair final : public ExposureCamera {
public:
    StereoCameraPair(ExposureCamera &left, ExposureCamera &right);
    ExposureLimits limits() const override;
    ExposureSettings apply(const ExposureSettings &settings) override;
    ExposureSettings current() const override { return m_left.current(); }
    /// Grabs both; `frame` is the left image (the one measured by default).
    bool grab(cv::Mat &frame, double &timestamp) override;
    bool grabPair(cv::Mat &left, cv::Mat &right, double &timestamp);

private:
    ExposureCamera &m_left;
    ExposureCamera &m_right;
};

/// Glue between a camera and a controller: grab, measure H_ct under the mask, process, apply.
/// The frame's settings are taken as the camera's current() before the grab, i.e. settings
/// are assumed to reach the sensor by the next frame; a camera with a deeper pipeline should
/// report per-frame metadata through current() (the controller works from it, so it does
/// not double-correct; see the sensor-latency tests).
class ExposureLoop {
public:
    /// `mask`: CV_8UC1 ROI for the measurement (thesis 4.2.2), empty = whole image.
    ExposureLoop(ExposureCamera &camera, ExposureController &controller, cv::Mat mask = {});
    /// One frame through the loop; false when the camera delivered none.
    bool step(cv::Mat *frame = nullptr, double *hct = nullptr);
    void setMask(const cv::Mat &mask) { m_mask = mask; }

private:
    ExposureCamera &m_camera;
    ExposureController &m_controller;
    cv::Mat m_mask;
};

} // namespace quadrobot::vision
