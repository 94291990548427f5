// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/vision/exposure_camera.h"

#include <opencv2/videoio.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace quadrobot::vision {

/// One V4L2 control value (id from <linux/videodev2.h>, e.g. V4L2_CID_GAIN).
struct V4l2Control {
    std::uint32_t id = 0;
    std::int32_t value = 0;
    bool operator==(const V4l2Control &) const = default;
};

/// A control's range as VIDIOC_QUERYCTRL reports it.
struct V4l2ControlRange {
    std::int32_t minimum = 0;
    std::int32_t maximum = 0;
    std::int32_t step = 1;
    std::int32_t defaultValue = 0;
};

/// Pure mapping between ExposureSettings and V4L2 control values, no syscalls, so it is
/// testable without a device. V4L2_CID_EXPOSURE_ABSOLUTE is in units of 100 µs (V4L2 spec);
/// V4L2_CID_GAIN has driver-defined units, mapped linearly in dB over its range.
class V4l2ExposureMapping {
public:
    /// 100 µs: the unit of V4L2_CID_EXPOSURE_ABSOLUTE.
    static constexpr double kExposureUnit = 100e-6;

    struct Params {
        double gainMinDb = 0.0;  ///< dB at the gain control's minimum
        double gainMaxDb = 24.0; ///< dB at its maximum (UVC leaves this to the sensor; set it
                                 ///< from the sensor datasheet, 24 dB is the Flea3's range)
    };

    V4l2ExposureMapping(const V4l2ControlRange &exposure, const V4l2ControlRange &gain,
                        const Params &params);

    /// Auto modes off: V4L2_CID_EXPOSURE_AUTO = V4L2_EXPOSURE_MANUAL, V4L2_CID_AUTOGAIN = 0.
    static std::vector<V4l2Control> manualModeControls();
    /// exposure_absolute and gain for `settings`, rounded to the control step and clamped.
    std::vector<V4l2Control> toControls(const ExposureSettings &settings) const;
    /// The settings that control values mean.
    ExposureSettings fromControls(std::int32_t exposureAbsolute, std::int32_t gain) const;
    /// The shutter and gain range the controls span.
    ExposureLimits limits() const;

private:
    static std::int32_t snap(double value, const V4l2ControlRange &range);

    V4l2ControlRange m_exposure;
    V4l2ControlRange m_gain;
    Params m_params;
};

/// Control access to a V4L2 device: the seam between the camera logic and the syscalls.
class V4l2ControlDevice {
public:
    virtual ~V4l2ControlDevice() = default;
    virtual std::optional<V4l2ControlRange> query(std::uint32_t id) = 0;
    virtual bool set(std::uint32_t id, std::int32_t value) = 0;
    virtual std::optional<std::int32_t> get(std::uint32_t id) = 0;
};

/// The real device node: open(2) and VIDIOC_QUERYCTRL / VIDIOC_S_CTRL / VIDIOC_G_CTRL.
class V4l2DeviceFile final : public V4l2ControlDevice {
public:
    /// Throws std::system_error naming `path` when it cannot be opened.
    explicit V4l2DeviceFile(const std::string &path);
    ~V4l2DeviceFile() override;
    V4l2DeviceFile(const V4l2DeviceFile &) = delete;
    V4l2DeviceFile &operator=(const V4l2DeviceFile &) = delete;

    std::optional<V4l2ControlRange> query(std::uint32_t id) override;
    bool set(std::uint32_t id, std::int32_t value) override;
    std::optional<std::int32_t> get(std::uint32_t id) override;

private:
    int m_fd = -1;
};

/// A V4L2 camera under external exposure control: auto modes switched off at construction,
/// shutter and gain through the controls, frames through cv::VideoCapture (CAP_V4L2).
class V4l2Camera final : public ExposureCamera {
public:
    /// Opens `devicePath` (e.g. "/dev/video0") for controls and frames. Throws
    /// std::runtime_error when a device or a needed control is missing.
    static std::unique_ptr<V4l2Camera> open(const std::string &devicePath,
                                            const V4l2ExposureMapping::Params &params = {});
    /// `capture` may be null (controls only, e.g. in tests).
    V4l2Camera(std::unique_ptr<V4l2ControlDevice> controls,
               std::unique_ptr<cv::VideoCapture> capture,
               const V4l2ExposureMapping::Params &params = {});
    ~V4l2Camera() override;

    ExposureLimits limits() const override { return m_mapping.limits(); }
    ExposureSettings apply(const ExposureSettings &settings) override;
    ExposureSettings current() const override { return m_current; }
    bool grab(cv::Mat &frame, double &timestamp) override;

private:
    static V4l2ControlRange require(V4l2ControlDevice &device, std::uint32_t id, const char *name);

    std::unique_ptr<V4l2ControlDevice> m_controls;
    std::unique_ptr<cv::VideoCapture> m_capture;
    V4l2ExposureMapping m_mapping;
    ExposureSettings m_current;
};

} // namespace quadrobot::vision
