// SPDX-License-Identifier: GPL-3.0-or-later
// The Cyclops stereo camera as an RGB-D source (thesis 4.1.2 acquisition stage: the stereo
// output "requires additional processing, namely, image rectification and stereo matching";
// 4.3 Cyclops). No PCL here: the cloud is plain RgbdFrame data.
#include "quadrobot/vision/stereo_rgbd_source.h"

#include "quadrobot/vision/exposure_camera.h"
#include "quadrobot/vision/exposure_measure.h"
#include "quadrobot/vision/stereo_algorithm.h"
#include "quadrobot/vision/v4l2_camera.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <limits>

namespace fs = std::filesystem;

namespace quadrobot::vision {

namespace {

double wallClockSeconds() {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
        .count();
}

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void setError(std::string *error, const std::string &text) {
    if (error)
        *error = text;
}

bool isMiddleburyScene(const fs::path &dir) {
    std::error_code ec;
    return fs::is_regular_file(dir / "im0.png", ec) && fs::is_regular_file(dir / "im1.png", ec) &&
           fs::is_regular_file(dir / "calib.txt", ec);
}

/// calib.txt (Middlebury) or an OpenCV YAML/XML stereo calibration; throws
/// std::runtime_error naming the file.
std::shared_ptr<const StereoCalibration> readAnyCalibration(const fs::path &file, int *ndisp) {
    if (file.extension() == ".txt") {
        const MiddleburyCalib m = readMiddleburyCalib(file);
        if (ndisp)
            *ndisp = m.ndisp;
        return std::make_shared<const StereoCalibration>(calibrationFromMiddlebury(m));
    }
    if (ndisp)
        *ndisp = 0;
    return std::make_shared<const StereoCalibration>(readStereoCalibration(file));
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

bool isImageFile(const fs::path &p) {
    const std::string ext = lower(p.extension().string());
    return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".pgm" || ext == ".ppm" ||
           ext == ".bmp";
}

/// The right image's name for a left image's: the word "left" (any case, kept) replaced.
std::optional<std::string> rightNameFor(const std::string &leftName) {
    const std::size_t at = lower(leftName).find("left");
    if (at == std::string::npos)
        return std::nullopt;
    std::string right = leftName;
    const bool upper = std::isupper(static_cast<unsigned char>(leftName[at + 1])) != 0;
    const bool capital = std::isupper(static_cast<unsigned char>(leftName[at])) != 0;
    std::string word = upper ? "RIGHT" : (capital ? "Right" : "right");
    right.replace(at, 4, word);
    return right;
}

} // namespace

// ------------------------------------------------------------------------- folder source

StereoFolderSource::StereoFolderSource(fs::path folder, bool loop, double periodSec, bool still,
                                       std::vector<Item> items)
    : m_folder(std::move(folder))
    , m_loop(loop)
    , m_period(periodSec)
    , m_still(still)
    , m_items(std::move(items)) {}

std::unique_ptr<StereoFolderSource> StereoFolderSource::open(const fs::path &folder, bool loop,
                                                             const fs::path &calibration,
                                                             std::string *error, double periodSec) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) {
        setError(error, folder.string() + ": no such folder");
        return nullptr;
    }
    std::vector<Item> items;
    try {
        if (isMiddleburyScene(folder)) {
            Item it{folder / "im0.png", folder / "im1.png", nullptr, 0, std::nullopt};
            it.calibration = readAnyCalibration(
                calibration.empty() ? folder / "calib.txt" : calibration, &it.numDisparities);
            items.push_back(std::move(it));
            return std::unique_ptr<StereoFolderSource>(
                new StereoFolderSource(folder, loop, periodSec, true, std::move(items)));
        }
        std::vector<fs::path> entries;
        for (const auto &e : fs::directory_iterator(folder, ec))
            entries.push_back(e.path());
        std::sort(entries.begin(), entries.end());
        for (const auto &dir : entries) // a folder of Middlebury scenes
            if (fs::is_directory(dir, ec) && isMiddleburyScene(dir)) {
                Item it{dir / "im0.png", dir / "im1.png", nullptr, 0, std::nullopt};
                it.calibration = readAnyCalibration(dir / "calib.txt", &it.numDisparities);
                items.push_back(std::move(it));
            }
        if (items.empty()) { // a recording: left/right files + one calibration
            std::shared_ptr<const StereoCalibration> calib;
            int ndisp = 0;
            if (!calibration.empty()) {
                calib = readAnyCalibration(calibration, &ndisp);
            } else if (fs::is_regular_file(folder / "calib.txt", ec)) {
                calib = readAnyCalibration(folder / "calib.txt", &ndisp);
            } else {
                for (const auto &p : entries) {
                    const std::string ext = lower(p.extension().string());
                    if (ext != ".yml" && ext != ".yaml" && ext != ".xml")
                        continue;
                    try { // e.g. OpenCV's stereo_calib.xml is an image list, not a calibration
                        calib = readAnyCalibration(p, &ndisp);
                        break;
                    } catch (const std::exception &) {
                    }
                }
            }
            for (const auto &p : entries) {
                if (!fs::is_regular_file(p, ec) || !isImageFile(p))
                    continue;
                const auto rightName = rightNameFor(p.filename().string());
                if (!rightName)
                    continue;
                const fs::path right = p.parent_path() / *rightName;
                if (!fs::is_regular_file(right, ec)) {
                    setError(error, p.string() + ": no matching right image " + right.string());
                    return nullptr;
                }
                items.push_back(
                    Item{p, right, calib, ndisp, timestampFromFileName(p.filename().string())});
            }
            if (items.empty()) {
                setError(error, folder.string() +
                                    ": no stereo pairs (im0.png/im1.png + calib.txt, scene "
                                    "folders, or left*/right* images)");
                return nullptr;
            }
            if (!calib) {
                setError(error, folder.string() +
                                    ": no calibration (calib.txt or a stereo .yml/.xml; or "
                                    "give one)");
                return nullptr;
            }
        }
    } catch (const std::exception &e) { // the readers name the file
        setError(error, e.what());
        return nullptr;
    }
    return std::unique_ptr<StereoFolderSource>(
        new StereoFolderSource(folder, loop, periodSec, false, std::move(items)));
}

std::optional<StereoPair> StereoFolderSource::next(std::string *error) {
    if (m_done || (m_next >= m_items.size() && !m_loop)) {
        m_done = true;
        setError(error, "end of sequence");
        return std::nullopt;
    }
    if (m_next >= m_items.size()) {
        m_next = 0;
        m_loopOffset = m_lastStamp + m_period; // the replay continues after the last pair
    }
    const Item &it = m_items[m_next++];
    if (m_still && !m_loop)
        m_done = true;
    StereoPair pair;
    if (m_still && !m_stillLeft.empty()) { // a still camera: decode the files once
        pair.left = m_stillLeft;
        pair.right = m_stillRight;
    } else {
        pair.left = cv::imread(it.left.string(), cv::IMREAD_COLOR);
        pair.right = cv::imread(it.right.string(), cv::IMREAD_COLOR);
    }
    for (const auto &[img, path] : {std::pair{&pair.left, &it.left}, {&pair.right, &it.right}})
        if (img->empty()) {
            setError(error, path->string() + ": not a readable image");
            return std::nullopt;
        }
    if (m_still) {
        m_stillLeft = pair.left;
        m_stillRight = pair.right;
    }
    const cv::Size expected = it.calibration->imageSize;
    if (pair.left.size() != expected || pair.right.size() != expected) {
        setError(error, it.left.string() + ": pair is " + std::to_string(pair.left.cols) + "x" +
                            std::to_string(pair.left.rows) + " / " +
                            std::to_string(pair.right.cols) + "x" +
                            std::to_string(pair.right.rows) + ", the calibration is for " +
                            std::to_string(expected.width) + "x" + std::to_string(expected.height));
        return std::nullopt;
    }
    double t;
    if (m_still) {
        t = wallClockSeconds();
    } else if (it.stamp) {
        const double first = m_items.front().stamp.value_or(*it.stamp);
        t = m_loopOffset > 0.0 ? m_loopOffset + (*it.stamp - first) : *it.stamp;
    } else {
        t = m_lastStamp < 0.0 ? 0.0 : m_lastStamp + m_period;
    }
    // A clock step back (NTP) or an unordered stamp must not make time run backwards for the
    // tracker; the smallest step a double keeps at epoch seconds is ~0.1 µs.
    if (m_lastStamp >= 0.0 && t <= m_lastStamp)
        t = m_lastStamp + 1e-6;
    m_lastStamp = t;
    pair.timestamp = t;
    pair.origin = it.left.string();
    pair.calibration = it.calibration;
    pair.numDisparities = it.numDisparities;
    return pair;
}

std::string StereoFolderSource::describe() const {
    if (m_still)
        return "stereo scene " + m_folder.string();
    return "stereo pairs " + m_folder.string() + " (" + std::to_string(m_items.size()) + " pairs)";
}

// ------------------------------------------------------------------------- live camera

struct StereoCameraSource::Impl {
    std::string leftDevice;
    std::string rightDevice;
    std::unique_ptr<V4l2Camera> left;
    std::unique_ptr<V4l2Camera> right;
    std::unique_ptr<StereoCameraPair> pair;
    CascadeExposureController exposure; // thesis fig. 4.13, one setting for both sensors
    std::shared_ptr<const StereoCalibration> calibration;
    double lastStamp = -1.0;
};

StereoCameraSource::StereoCameraSource(std::unique_ptr<Impl> impl)
    : m_impl(std::move(impl)) {}
StereoCameraSource::~StereoCameraSource() = default;

std::unique_ptr<StereoCameraSource> StereoCameraSource::open(const std::string &leftDevice,
                                                             const std::string &rightDevice,
                                                             const fs::path &calibration,
                                                             std::string *error) {
    auto impl = std::make_unique<Impl>();
    impl->leftDevice = leftDevice;
    impl->rightDevice = rightDevice;
    try {
        if (calibration.empty())
            throw std::runtime_error("stereo camera " + leftDevice + " + " + rightDevice +
                                     ": no calibration file given");
        impl->calibration = readAnyCalibration(calibration, nullptr);
        impl->left = V4l2Camera::open(leftDevice);
        impl->right = V4l2Camera::open(rightDevice);
    } catch (const std::exception &e) { // names the device or file
        setError(error, e.what());
        return nullptr;
    }
    impl->pair = std::make_unique<StereoCameraPair>(*impl->left, *impl->right);
    impl->exposure.configure(impl->pair->limits(), impl->pair->current());
    return std::unique_ptr<StereoCameraSource>(new StereoCameraSource(std::move(impl)));
}

std::optional<StereoPair> StereoCameraSource::next(std::string *error) {
    Impl &d = *m_impl;
    StereoPair pair;
    const ExposureSettings used = d.pair->current();
    double t = 0.0;
    if (!d.pair->grabPair(pair.left, pair.right, t) || pair.left.empty() || pair.right.empty()) {
        setError(error, "stereo camera " + d.leftDevice + " + " + d.rightDevice +
                            ": no frame (unplugged?)");
        return std::nullopt;
    }
    // The exposure loop of ExposureLoop::step, on the pair: meter the left view, set both.
    const ExposureStats stats = measureExposure(pair.left);
    FrameStats fs;
    fs.timestamp = t;
    fs.hct = stats.hct;
    fs.clippedHigh = stats.clippedHigh;
    fs.clippedLow = stats.clippedLow;
    fs.applied = used;
    d.pair->apply(d.exposure.process(fs));
    if (pair.left.size() != d.calibration->imageSize ||
        pair.right.size() != d.calibration->imageSize) {
        setError(error, "stereo camera " + d.leftDevice + ": frames are " +
                            std::to_string(pair.left.cols) + "x" + std::to_string(pair.left.rows) +
                            ", the calibration is for " +
                            std::to_string(d.calibration->imageSize.width) + "x" +
                            std::to_string(d.calibration->imageSize.height));
        return std::nullopt;
    }
    if (d.lastStamp >= 0.0 && t <= d.lastStamp)
        t = d.lastStamp + 1e-6;
    d.lastStamp = t;
    pair.timestamp = t;
    pair.origin = d.leftDevice + " + " + d.rightDevice;
    pair.calibration = d.calibration;
    return pair;
}

std::string StereoCameraSource::describe() const {
    return "stereo camera " + m_impl->leftDevice + " + " + m_impl->rightDevice;
}

// ------------------------------------------------------------------------- RGB-D source

StereoRgbdParams::StereoRgbdParams() {
    depth.cyclops = tunedCyclopsParams();
}

StereoRgbdSource::StereoRgbdSource(std::unique_ptr<StereoPairSource> pairs, StereoRgbdParams params)
    : m_pairs(std::move(pairs))
    , m_params(std::move(params)) {}

StereoRgbdSource::~StereoRgbdSource() = default;

RgbdFrame toRgbdFrame(const PointCloudXYZRGB &cloud) {
    RgbdFrame frame;
    frame.width = cloud.xyz.cols;
    frame.height = cloud.xyz.rows;
    frame.points.resize(std::size_t(frame.width) * std::size_t(frame.height));
    for (int v = 0; v < frame.height; ++v) {
        const cv::Vec3f *xyz = cloud.xyz.ptr<cv::Vec3f>(v);
        const cv::Vec3b *bgr = cloud.bgr.ptr<cv::Vec3b>(v);
        RgbdPoint *out = &frame.points[std::size_t(v) * std::size_t(frame.width)];
        for (int u = 0; u < frame.width; ++u) {
            out[u].x = xyz[u][0];
            out[u].y = xyz[u][1];
            out[u].z = xyz[u][2];
            out[u].b = bgr[u][0];
            out[u].g = bgr[u][1];
            out[u].r = bgr[u][2];
        }
    }
    return frame;
}

std::optional<RgbdFrame> StereoRgbdSource::grab(std::string *error) {
    m_timings = {};
    auto t0 = std::chrono::steady_clock::now();
    auto pair = m_pairs->next(error);
    m_timings.read = msSince(t0);
    if (!pair)
        return std::nullopt;
    const int numDisparities = m_params.numDisparities > 0 ? m_params.numDisparities
                               : pair->numDisparities > 0
                                   ? pair->numDisparities
                                   : StereoRgbdParams::kDefaultNumDisparities;
    try {
        // Rectification maps are built once per calibration (a folder of Middlebury scenes
        // changes it per scene; a camera never does).
        if (!m_depth || pair->calibration != m_depthCalibration ||
            numDisparities != m_depthDisparities) {
            StereoDepthParams p = m_params.depth;
            p.cyclops.numDisparities = numDisparities;
            m_depth = std::make_unique<StereoDepthSource>(*pair->calibration, p);
            m_depthCalibration = pair->calibration;
            m_depthDisparities = numDisparities;
        }
        t0 = std::chrono::steady_clock::now();
        m_last = m_depth->compute(pair->left, pair->right);
        m_timings.match = msSince(t0);
    } catch (const std::exception &e) { // bad calibration, odd image type: this pair only
        setError(error, pair->origin + ": " + e.what());
        return std::nullopt;
    }
    t0 = std::chrono::steady_clock::now();
    RgbdFrame frame = toRgbdFrame(m_last.cloud);
    frame.timestamp = pair->timestamp;
    frame.origin = pair->origin;
    m_timings.convert = msSince(t0);
    return frame;
}

std::string StereoRgbdSource::describe() const {
    return "Cyclops " + m_pairs->describe();
}

} // namespace quadrobot::vision
