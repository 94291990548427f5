// SPDX-License-Identifier: GPL-3.0-or-later
// One entry point for every RGB-D source (issue 10 item 1), so the ObjectHandler and
// object_eval select a source by configuration alone.
#include "quadrobot/vision/rgbd_source_factory.h"
#include "quadrobot/vision/openni2_source.h"
#include "quadrobot/vision/stereo_algorithm.h"
#include "quadrobot/vision/stereo_rgbd_source.h"

namespace quadrobot::vision {

std::optional<RgbdSourceType> parseRgbdSourceType(const std::string &name) {
    if (name == "pcd")
        return RgbdSourceType::Pcd;
    if (name == "stereo")
        return RgbdSourceType::Stereo;
    if (name == "openni2")
        return RgbdSourceType::OpenNI2;
    return std::nullopt;
}

std::unique_ptr<RgbdSource> openRgbdSource(const RgbdSourceConfig &config, std::string *error) {
    switch (config.type) {
    case RgbdSourceType::Pcd:
        if (config.path.empty()) {
            if (error)
                *error = "PCD source: no file or folder given";
            return nullptr;
        }
        return openRgbdSource(config.path, config.loop, error);
    case RgbdSourceType::OpenNI2:
        return OpenNI2Source::open(config.device, error);
    case RgbdSourceType::Stereo: {
        StereoRgbdParams params;
        try {
            params.depth.cyclops = parseCyclopsOptions(config.cyclopsOptions, params.depth.cyclops);
        } catch (const std::exception &e) {
            if (error)
                *error =
                    "stereo source: Cyclops options '" + config.cyclopsOptions + "': " + e.what();
            return nullptr;
        }
        params.numDisparities = config.numDisparities;
        params.depth.maxDepth = config.maxDepth;
        std::unique_ptr<StereoPairSource> pairs;
        if (!config.path.empty())
            pairs = StereoFolderSource::open(config.path, config.loop, config.calibration, error);
        else if (!config.leftDevice.empty() && !config.rightDevice.empty())
            pairs = StereoCameraSource::open(config.leftDevice, config.rightDevice,
                                             config.calibration, error);
        else if (error)
            *error = "stereo source: give a folder of pairs or both camera devices";
        if (!pairs)
            return nullptr;
        return std::make_unique<StereoRgbdSource>(std::move(pairs), std::move(params));
    }
    }
    return nullptr;
}

} // namespace quadrobot::vision
