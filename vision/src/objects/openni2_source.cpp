// SPDX-License-Identifier: GPL-3.0-or-later
// Kinect v1 / Xtion through PCL's OpenNI2Grabber (thesis 4.1.2: the structured-light camera of
// the acquisition stage). The only translation unit that includes PCL's io/OpenNI2 headers;
// built without them (QUADROBOT_HAVE_OPENNI2 unset) the source reports that it is missing.
#include "quadrobot/vision/openni2_source.h"

#if QUADROBOT_HAVE_OPENNI2
#include <pcl/pcl_config.h>
#endif

#if QUADROBOT_HAVE_OPENNI2 && defined(HAVE_OPENNI2)
#include <pcl/io/openni2/openni2_device_manager.h>
#include <pcl/io/openni2_grabber.h>
#include <pcl/point_types.h>

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#endif

namespace quadrobot::vision {

namespace {
void setError(std::string *error, const std::string &text) {
    if (error)
        *error = text;
}
} // namespace

#if QUADROBOT_HAVE_OPENNI2 && defined(HAVE_OPENNI2)

bool openNI2Available() {
    return true;
}

std::vector<std::string> openNI2Devices(std::string *error) {
    try {
        const auto uris =
            pcl::io::openni2::OpenNI2DeviceManager::getInstance()->getConnectedDeviceURIs();
        return uris ? *uris : std::vector<std::string>{};
    } catch (const std::exception &e) { // the runtime could not initialise
        setError(error, std::string("OpenNI2: ") + e.what());
        return {};
    }
}

struct OpenNI2Source::Impl {
    std::string name;
    std::mutex mutex;
    std::condition_variable arrived;
    std::optional<RgbdFrame> latest; ///< newest cloud not yet handed out (older ones dropped)
    double lastStamp = -1.0;
    /// Last, so it is destroyed first: its thread calls onCloud() until it is gone.
    std::unique_ptr<pcl::io::OpenNI2Grabber> grabber;

    // Runs on the grabber's thread: copy out of PCL's types, keep only the newest frame so a
    // slow pipeline works on the present, not on a queue of the past.
    void onCloud(const pcl::PointCloud<pcl::PointXYZRGBA>::ConstPtr &cloud) {
        RgbdFrame f;
        f.width = int(cloud->width);
        f.height = int(cloud->height);
        f.points.resize(cloud->size());
        for (std::size_t i = 0; i < cloud->size(); ++i) {
            const auto &p = (*cloud)[i];
            f.points[i] = RgbdPoint{p.x, p.y, p.z, p.r, p.g, p.b, 0};
        }
        // OpenNI2 stamps frames in microseconds of the device clock.
        f.timestamp = double(cloud->header.stamp) * 1e-6;
        f.origin = name;
        {
            const std::lock_guard<std::mutex> lock(mutex);
            latest = std::move(f);
        }
        arrived.notify_one();
    }
};

OpenNI2Source::OpenNI2Source(std::unique_ptr<Impl> impl)
    : m_impl(std::move(impl)) {}

OpenNI2Source::~OpenNI2Source() {
    if (m_impl && m_impl->grabber) {
        try {
            m_impl->grabber->stop();
        } catch (const std::exception &) { // an unplugged device may fail to stop; nothing lost
        }
    }
}

std::unique_ptr<OpenNI2Source> OpenNI2Source::open(const std::string &device, std::string *error) {
    const bool isFile = device.find('.') != std::string::npos; // PCL's rule for .oni paths
    if (!isFile) {
        std::string why;
        const auto devices = openNI2Devices(&why);
        if (!why.empty()) {
            setError(error, why);
            return nullptr;
        }
        if (devices.empty()) {
            setError(error, "OpenNI2: no device connected (Kinect v1 / Xtion)");
            return nullptr;
        }
    }
    auto impl = std::make_unique<Impl>();
    try {
        impl->grabber = std::make_unique<pcl::io::OpenNI2Grabber>(device);
        impl->name = "OpenNI2 " + impl->grabber->getDevice()->getName() + " " +
                     impl->grabber->getDevice()->getUri();
        Impl *self = impl.get();
        std::function<void(const pcl::PointCloud<pcl::PointXYZRGBA>::ConstPtr &)> callback =
            [self](const pcl::PointCloud<pcl::PointXYZRGBA>::ConstPtr &cloud) {
                self->onCloud(cloud);
            };
        impl->grabber->registerCallback(callback);
        impl->grabber->start();
    } catch (const std::exception &e) { // pcl::IOException: busy, unsupported mode, ...
        setError(error, "OpenNI2 device " + (device.empty() ? std::string("(first)") : device) +
                            ": " + e.what());
        return nullptr;
    }
    return std::unique_ptr<OpenNI2Source>(new OpenNI2Source(std::move(impl)));
}

std::optional<RgbdFrame> OpenNI2Source::grab(std::string *error) {
    Impl &d = *m_impl;
    std::unique_lock<std::mutex> lock(d.mutex);
    if (!d.arrived.wait_for(lock, std::chrono::milliseconds(kFrameWaitMs),
                            [&] { return d.latest.has_value(); })) {
        setError(error,
                 d.name + ": no frame for " + std::to_string(kFrameWaitMs) + " ms (unplugged?)");
        return std::nullopt;
    }
    RgbdFrame f = std::move(*d.latest);
    d.latest.reset();
    lock.unlock();
    if (d.lastStamp >= 0.0 && f.timestamp <= d.lastStamp) // device clock reset (re-plugged)
        f.timestamp = d.lastStamp + 1e-6;
    d.lastStamp = f.timestamp;
    return f;
}

std::string OpenNI2Source::describe() const {
    return m_impl->name;
}

#else // no OpenNI2 in this build

bool openNI2Available() {
    return false;
}

std::vector<std::string> openNI2Devices(std::string *error) {
    setError(error, "OpenNI2: not available in this build (PCL without OpenNI2)");
    return {};
}

struct OpenNI2Source::Impl {};

OpenNI2Source::OpenNI2Source(std::unique_ptr<Impl> impl)
    : m_impl(std::move(impl)) {}
OpenNI2Source::~OpenNI2Source() = default;

std::unique_ptr<OpenNI2Source> OpenNI2Source::open(const std::string &, std::string *error) {
    setError(error, "OpenNI2: not available in this build (PCL without OpenNI2)");
    return nullptr;
}

std::optional<RgbdFrame> OpenNI2Source::grab(std::string *error) {
    setError(error, "OpenNI2: not available in this build");
    return std::nullopt;
}

std::string OpenNI2Source::describe() const {
    return "OpenNI2 (not available)";
}

#endif

} // namespace quadrobot::vision
