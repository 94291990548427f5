// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/vision/rgbd_source.h"
#include "quadrobot/vision/stereo_camera.h"

#include <opencv2/core.hpp>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace quadrobot::vision {

/// One stereo pair as a camera or a recording delivers it, with the calibration it was
/// taken with (a folder of Middlebury scenes has one per scene).
struct StereoPair {
    cv::Mat left;         ///< CV_8UC3 BGR or CV_8UC1, calibration->imageSize
    cv::Mat right;        ///< same size and type as left
    double timestamp = 0; ///< capture time, s (increasing within a source)
    std::string origin;   ///< files or devices, for messages
    std::shared_ptr<const StereoCalibration> calibration;
    /// Disparity search range the data states (Middlebury calib.txt ndisp), pixels; 0 = none.
    int numDisparities = 0;
};

/// Anything that delivers stereo pairs: files or a live camera pair.
class StereoPairSource {
public:
    virtual ~StereoPairSource() = default;
    /// The next pair, or nullopt with *error set ("end of sequence" at the end of a
    /// non-looping recording).
    virtual std::optional<StereoPair> next(std::string *error) = 0;
    virtual std::string describe() const = 0;
};

/// Stereo pairs from a folder, in one of three layouts:
/// - a Middlebury 2014 scene (im0.png, im1.png, calib.txt): one still pair, delivered once or
///   (`loop`) again and again with the wall-clock time of each grab, like PcdFileSource;
/// - a folder of such scene folders: each scene in name order, with its own calib.txt;
/// - a recording: files named `...left...` and `...right...` (png, jpg, pgm, ppm, bmp) that
///   differ only in that word (left01.jpg / right01.jpg, cam_left_0001.png / ...), in name
///   order, with one calibration for all: `calibration` when given, else the folder's
///   calib.txt, else the first *.yml / *.yaml / *.xml there that readStereoCalibration reads.
///   Timestamps come from PCL-grabber-style stamps in the names (timestampFromFileName),
///   else `periodSec` apart. Raw pairs are rectified with the calibration.
/// With `loop` a sequence restarts and its timestamps keep increasing.
class StereoFolderSource final : public StereoPairSource {
public:
    /// nullptr and *error ("folder: reason") when the folder has no pairs, a calibration is
    /// missing or unreadable.
    static std::unique_ptr<StereoFolderSource> open(const std::filesystem::path &folder, bool loop,
                                                    const std::filesystem::path &calibration,
                                                    std::string *error,
                                                    double periodSec = 1.0 / 30.0);

    std::optional<StereoPair> next(std::string *error) override;
    std::string describe() const override;
    std::size_t size() const { return m_items.size(); } ///< pairs in one pass

private:
    struct Item {
        std::filesystem::path left;
        std::filesystem::path right;
        std::shared_ptr<const StereoCalibration> calibration;
        int numDisparities = 0;
        std::optional<double> stamp; ///< from the file name
    };
    StereoFolderSource(std::filesystem::path folder, bool loop, double periodSec, bool still,
                       std::vector<Item> items);

    std::filesystem::path m_folder;
    bool m_loop;
    double m_period;
    bool m_still; ///< one Middlebury scene: wall-clock stamps like a still camera
    std::vector<Item> m_items;
    std::size_t m_next = 0;
    bool m_done = false;
    double m_loopOffset = 0.0;
    double m_lastStamp = -1.0;
    cv::Mat m_stillLeft; ///< the still scene's decoded pair (shared, never written to)
    cv::Mat m_stillRight;
};

/// A live stereo camera: two V4L2 devices ("/dev/video0", "/dev/video1") with a calibration
/// file (readStereoCalibration). Both sensors run with the one shutter and gain the shared
/// exposure controller (thesis 4.2, CascadeExposureController) computes from the left
/// image, as StereoDepthSource requires.
class StereoCameraSource final : public StereoPairSource {
public:
    /// nullptr and *error naming the device or file when one cannot be opened.
    static std::unique_ptr<StereoCameraSource> open(const std::string &leftDevice,
                                                    const std::string &rightDevice,
                                                    const std::filesystem::path &calibration,
                                                    std::string *error);
    ~StereoCameraSource() override;

    std::optional<StereoPair> next(std::string *error) override;
    std::string describe() const override;

private:
    struct Impl;
    explicit StereoCameraSource(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> m_impl;
};

/// Parameters of StereoRgbdSource.
struct StereoRgbdParams {
    /// Cyclops configuration (tunedCyclopsParams(), docs/stereo.md), rectification alpha and
    /// the depth cut.
    StereoDepthParams depth;
    /// Disparity search range, pixels; 0 = the pair's own (Middlebury ndisp), else
    /// kDefaultNumDisparities.
    int numDisparities = 0;
    /// 64 px: at f = 600 px and a 6 cm baseline everything beyond 0.56 m is found, the near
    /// edge of a table seen from a wheelchair-mounted camera.
    static constexpr int kDefaultNumDisparities = 64;

    StereoRgbdParams();
};

/// Time spent on the last stereo frame, ms.
struct StereoTimings {
    double read = 0;    ///< getting the pair (file decoding or camera)
    double match = 0;   ///< rectification + Cyclops (wall)
    double convert = 0; ///< reprojection into the organised cloud
    double total() const { return read + match + convert; }
};

/// The stereo camera as an RgbdSource (thesis 4.1.2 acquisition: "rectification and stereo
/// matching ... also produces depth images"): each pair is rectified, matched with Cyclops
/// (thesis 4.3) and reprojected with its calibration, Z = f·B / (d + doffs),
/// X = (u − cx)·Z / f, Y = (v − cy)·Z / f, into an organised cloud of the left image's size:
/// colour from the rectified left image, NaN where Cyclops gave no disparity or the depth is
/// beyond params.depth.maxDepth.
class StereoRgbdSource final : public RgbdSource {
public:
    StereoRgbdSource(std::unique_ptr<StereoPairSource> pairs, StereoRgbdParams params);
    ~StereoRgbdSource() override;

    std::optional<RgbdFrame> grab(std::string *error) override;
    std::string describe() const override;

    /// The rectified pair and disparity of the last frame, for visualisation and tuning.
    const StereoRgbdFrame &lastStereoFrame() const { return m_last; }
    const StereoTimings &lastTimings() const { return m_timings; }

private:
    std::unique_ptr<StereoPairSource> m_pairs;
    StereoRgbdParams m_params;
    std::unique_ptr<StereoDepthSource> m_depth;
    std::shared_ptr<const StereoCalibration> m_depthCalibration; ///< what m_depth was built for
    int m_depthDisparities = 0;
    StereoRgbdFrame m_last;
    StereoTimings m_timings;
};

/// Copies a stereo cloud (CV_32FC3 metres + CV_8UC3 BGR) into an organised RgbdFrame.
RgbdFrame toRgbdFrame(const PointCloudXYZRGB &cloud);

} // namespace quadrobot::vision
