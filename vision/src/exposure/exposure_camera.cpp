// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/exposure_camera.h"

#include "quadrobot/vision/exposure_measure.h"

#include <algorithm>
#include <cmath>

namespace quadrobot::vision {

SimulatedCamera::SimulatedCamera(CameraSimulator &simulator, double fps,
                                 const ExposureLimits &limits)
    : m_simulator(simulator)
    , m_period(1.0 / fps)
    , m_limits(limits)
    , m_settings(simulator.quantise({limits.maxShutter, limits.minGainDb})) {}

ExposureSettings SimulatedCamera::apply(const ExposureSettings &settings) {
    m_settings = m_simulator.quantise(
        {std::clamp(settings.shutter, m_limits.minShutter, m_limits.maxShutter),
         std::clamp(settings.gainDb, m_limits.minGainDb, m_limits.maxGainDb)});
    return m_settings;
}

bool SimulatedCamera::grab(cv::Mat &frame, double &timestamp) {
    frame = m_simulator.capture(m_settings);
    timestamp = static_cast<double>(m_frame++) * m_period;
    return true;
}

StereoCameraPair::StereoCameraPair(ExposureCamera &left, ExposureCamera &right)
    : m_left(left)
    , m_right(right) {}

ExposureLimits StereoCameraPair::limits() const {
    const ExposureLimits a = m_left.limits();
    const ExposureLimits b = m_right.limits();
    return {std::max(a.minShutter, b.minShutter), std::min(a.maxShutter, b.maxShutter),
            std::max(a.minGainDb, b.minGainDb), std::min(a.maxGainDb, b.maxGainDb)};
}

ExposureSettings StereoCameraPair::apply(const ExposureSettings &settings) {
    const ExposureLimits l = limits();
    const ExposureSettings clamped{std::clamp(settings.shutter, l.minShutter, l.maxShutter),
                                   std::clamp(settings.gainDb, l.minGainDb, l.maxGainDb)};
    // Thesis 5.4.3: one set of parameters for both cameras. The right camera gets what the
    // left one really applied (after its quantisation), and if the right one quantises
    // differently the left is set again to the right's value, so both end up identical
    // whenever one camera's grid contains the other's (same model, or 1 µs vs 100 µs).
    const ExposureSettings left = m_left.apply(clamped);
    const ExposureSettings right = m_right.apply(left);
    if (right.shutter != left.shutter || right.gainDb != left.gainDb)
        return m_left.apply(right);
    return left;
}

bool StereoCameraPair::grab(cv::Mat &frame, double &timestamp) {
    cv::Mat right;
    return grabPair(frame, right, timestamp);
}

bool StereoCameraPair::grabPair(cv::Mat &left, cv::Mat &right, double &timestamp) {
    double rightTimestamp = 0.0;
    return m_left.grab(left, timestamp) && m_right.grab(right, rightTimestamp);
}

ExposureLoop::ExposureLoop(ExposureCamera &camera, ExposureController &controller, cv::Mat mask)
    : m_camera(camera)
    , m_controller(controller)
    , m_mask(std::move(mask)) {
    m_controller.configure(m_camera.limits(), m_camera.current());
}

bool ExposureLoop::step(cv::Mat *frameOut, double *hctOut) {
    cv::Mat frame;
    double timestamp = 0.0;
    const ExposureSettings used = m_camera.current();
    if (!m_camera.grab(frame, timestamp) || frame.empty())
        return false;
    const ExposureStats stats = measureExposure(frame, m_mask);
    FrameStats fs;
    fs.timestamp = timestamp;
    fs.hct = stats.hct;
    fs.clippedHigh = stats.clippedHigh;
    fs.clippedLow = stats.clippedLow;
    fs.applied = used;
    m_camera.apply(m_controller.process(fs));
    if (frameOut != nullptr)
        *frameOut = frame;
    if (hctOut != nullptr)
        *hctOut = stats.hct;
    return true;
}

} // namespace quadrobot::vision
