// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/v4l2_camera.h"

#include <opencv2/videoio.hpp>

#include <linux/videodev2.h>

#include <fcntl.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <system_error>

namespace quadrobot::vision {

// ---------------------------------------------------------------------------------------------
// V4l2ExposureMapping

V4l2ExposureMapping::V4l2ExposureMapping(const V4l2ControlRange &exposure,
                                         const V4l2ControlRange &gain, const Params &params)
    : m_exposure(exposure)
    , m_gain(gain)
    , m_params(params) {}

std::vector<V4l2Control> V4l2ExposureMapping::manualModeControls() {
    return {{V4L2_CID_EXPOSURE_AUTO, V4L2_EXPOSURE_MANUAL}, {V4L2_CID_AUTOGAIN, 0}};
}

std::int32_t V4l2ExposureMapping::snap(double value, const V4l2ControlRange &range) {
    // Round to the control's grid (minimum + n * step), then clamp: drivers reject or
    // silently round off-grid values, and we want to know exactly what was applied.
    const std::int32_t step = std::max(range.step, 1);
    const double steps = std::floor(static_cast<double>(range.maximum - range.minimum) / step);
    const double n = std::clamp(std::round((value - range.minimum) / step), 0.0, steps);
    return static_cast<std::int32_t>(range.minimum + n * step);
}

std::vector<V4l2Control> V4l2ExposureMapping::toControls(const ExposureSettings &settings) const {
    const double exposureUnits = settings.shutter / kExposureUnit;
    const double span = m_params.gainMaxDb - m_params.gainMinDb;
    const double fraction = span > 0.0 ? (settings.gainDb - m_params.gainMinDb) / span : 0.0;
    const double gainValue = m_gain.minimum + fraction * (m_gain.maximum - m_gain.minimum);
    return {{V4L2_CID_EXPOSURE_ABSOLUTE, snap(exposureUnits, m_exposure)},
            {V4L2_CID_GAIN, snap(gainValue, m_gain)}};
}

ExposureSettings V4l2ExposureMapping::fromControls(std::int32_t exposureAbsolute,
                                                   std::int32_t gain) const {
    const double range = static_cast<double>(m_gain.maximum - m_gain.minimum);
    const double fraction = range > 0.0 ? (gain - m_gain.minimum) / range : 0.0;
    return {exposureAbsolute * kExposureUnit,
            m_params.gainMinDb + fraction * (m_params.gainMaxDb - m_params.gainMinDb)};
}

ExposureLimits V4l2ExposureMapping::limits() const {
    // exposure_absolute 0 would be "no exposure": the shortest real one is one unit.
    return {std::max(m_exposure.minimum, 1) * kExposureUnit, m_exposure.maximum * kExposureUnit,
            m_params.gainMinDb, m_params.gainMaxDb};
}

// ---------------------------------------------------------------------------------------------
// V4l2DeviceFile

V4l2DeviceFile::V4l2DeviceFile(const std::string &path) {
    m_fd = ::open(path.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
    if (m_fd < 0)
        throw std::system_error(errno, std::generic_category(), "cannot open " + path);
}

V4l2DeviceFile::~V4l2DeviceFile() {
    if (m_fd >= 0)
        ::close(m_fd);
}

namespace {
// ioctl restarted on EINTR, as the V4L2 examples do.
int xioctl(int fd, unsigned long request, void *arg) {
    int r = 0;
    do {
        r = ::ioctl(fd, request, arg);
    } while (r == -1 && errno == EINTR);
    return r;
}
} // namespace

std::optional<V4l2ControlRange> V4l2DeviceFile::query(std::uint32_t id) {
    v4l2_queryctrl q{};
    q.id = id;
    if (xioctl(m_fd, VIDIOC_QUERYCTRL, &q) != 0 || (q.flags & V4L2_CTRL_FLAG_DISABLED) != 0)
        return std::nullopt;
    return V4l2ControlRange{q.minimum, q.maximum, q.step, q.default_value};
}

bool V4l2DeviceFile::set(std::uint32_t id, std::int32_t value) {
    v4l2_control c{};
    c.id = id;
    c.value = value;
    return xioctl(m_fd, VIDIOC_S_CTRL, &c) == 0;
}

std::optional<std::int32_t> V4l2DeviceFile::get(std::uint32_t id) {
    v4l2_control c{};
    c.id = id;
    if (xioctl(m_fd, VIDIOC_G_CTRL, &c) != 0)
        return std::nullopt;
    return c.value;
}

// ---------------------------------------------------------------------------------------------
// V4l2Camera

V4l2ControlRange V4l2Camera::require(V4l2ControlDevice &device, std::uint32_t id,
                                     const char *name) {
    const auto range = device.query(id);
    if (!range)
        throw std::runtime_error(std::string("V4L2 device has no ") + name + " control");
    return *range;
}

V4l2Camera::V4l2Camera(std::unique_ptr<V4l2ControlDevice> controls,
                       std::unique_ptr<cv::VideoCapture> capture,
                       const V4l2ExposureMapping::Params &params)
    : m_controls(std::move(controls))
    , m_capture(std::move(capture))
    , m_mapping(require(*m_controls, V4L2_CID_EXPOSURE_ABSOLUTE, "exposure_absolute"),
                require(*m_controls, V4L2_CID_GAIN, "gain"), params) {
    // Auto modes off first, or the driver overrides what we set. Exposure must go manual;
    // many UVC cameras have no separate AUTOGAIN (their gain follows EXPOSURE_AUTO), so a
    // missing AUTOGAIN control is fine, a refused one is not.
    for (const V4l2Control &c : V4l2ExposureMapping::manualModeControls()) {
        const bool optional = c.id == V4L2_CID_AUTOGAIN && !m_controls->query(c.id);
        if (!optional && !m_controls->set(c.id, c.value))
            throw std::runtime_error(c.id == V4L2_CID_EXPOSURE_AUTO
                                         ? "V4L2 device refused manual exposure mode"
                                         : "V4L2 device refused to switch auto gain off");
    }
    const auto exposure = m_controls->get(V4L2_CID_EXPOSURE_ABSOLUTE);
    const auto gain = m_controls->get(V4L2_CID_GAIN);
    m_current = m_mapping.fromControls(exposure.value_or(0), gain.value_or(0));
}

V4l2Camera::~V4l2Camera() = default;

std::unique_ptr<V4l2Camera> V4l2Camera::open(const std::string &devicePath,
                                             const V4l2ExposureMapping::Params &params) {
    auto controls = std::make_unique<V4l2DeviceFile>(devicePath);
    auto capture = std::make_unique<cv::VideoCapture>(devicePath, cv::CAP_V4L2);
    if (!capture->isOpened())
        throw std::runtime_error("OpenCV cannot capture from " + devicePath);
    return std::make_unique<V4l2Camera>(std::move(controls), std::move(capture), params);
}

ExposureSettings V4l2Camera::apply(const ExposureSettings &settings) {
    const std::vector<V4l2Control> controls = m_mapping.toControls(settings);
    for (const V4l2Control &c : controls)
        m_controls->set(c.id, c.value);
    // Read back: drivers may round or clamp further than the advertised step suggests.
    const auto exposure = m_controls->get(V4L2_CID_EXPOSURE_ABSOLUTE);
    const auto gain = m_controls->get(V4L2_CID_GAIN);
    m_current = m_mapping.fromControls(exposure.value_or(controls[0].value),
                                       gain.value_or(controls[1].value));
    return m_current;
}

bool V4l2Camera::grab(cv::Mat &frame, double &timestamp) {
    if (!m_capture || !m_capture->read(frame))
        return false;
    const double ms = m_capture->get(cv::CAP_PROP_POS_MSEC);
    timestamp =
        ms > 0.0
            ? ms / 1000.0
            : std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
                  .count();
    return true;
}

} // namespace quadrobot::vision
