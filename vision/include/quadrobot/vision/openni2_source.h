// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/vision/rgbd_source.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace quadrobot::vision {

/// True when this build has the OpenNI2 source (PCL's io library built with OpenNI2, as
/// Debian 12's libpcl-io1.13 is, and its headers present).
bool openNI2Available();

/// URIs of the OpenNI2 devices attached now (Xtion / PrimeSense through the PS1080 driver;
/// a Kinect v1 needs the OpenNI2-FreenectDriver, which Debian 12 does not ship). Empty and
/// *error set when the OpenNI2 runtime cannot start or this build has no OpenNI2.
std::vector<std::string> openNI2Devices(std::string *error = nullptr);

/// A Kinect v1 / Xtion through PCL's OpenNI2Grabber (thesis 4.1.2: "structured-light cameras
/// ... produce depth images internally"): organised 640x480 coloured clouds (depth registered
/// to the colour camera where the device supports it), NaN where the sensor has no depth,
/// timestamps from the device clock (s). The grabber runs its own thread; grab() returns the
/// newest cloud not yet delivered and waits at most kFrameWaitMs for one.
class OpenNI2Source final : public RgbdSource {
public:
    /// Up to 3 frame periods at 30 Hz: a live sensor delivers within one, so a longer wait
    /// means it stopped (unplugged) and the caller should hear about it.
    static constexpr int kFrameWaitMs = 100;

    /// `device`: empty = the first device; else a URI from openNI2Devices(), "#2" (the
    /// second device) or an .oni recording (PCL's grabber plays those as a device).
    /// nullptr and *error ("OpenNI2: no device connected", "OpenNI2 device ...: reason")
    /// when it cannot be opened.
    static std::unique_ptr<OpenNI2Source> open(const std::string &device, std::string *error);
    ~OpenNI2Source() override;
    OpenNI2Source(const OpenNI2Source &) = delete;
    OpenNI2Source &operator=(const OpenNI2Source &) = delete;

    std::optional<RgbdFrame> grab(std::string *error) override;
    std::string describe() const override;

private:
    struct Impl;
    explicit OpenNI2Source(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> m_impl;
};

} // namespace quadrobot::vision
