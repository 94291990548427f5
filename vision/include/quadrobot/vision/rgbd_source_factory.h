// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Selecting any RgbdSource by configuration (PCD, Cyclops stereo, OpenNI2). Kept apart from
// rgbd_source.h so the PCL translation units that include that header do not recompile when
// a source option is added.
#include "quadrobot/vision/rgbd_source.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace quadrobot::vision {

/// The kinds of RgbdSource a configuration can ask for.
enum class RgbdSourceType {
    Pcd,     ///< a .pcd file or a folder of them (openRgbdSource(path, loop))
    Stereo,  ///< the Cyclops stereo camera: recorded pairs or two V4L2 devices
    OpenNI2, ///< a Kinect v1 / Xtion through PCL's OpenNI2 grabber
};

/// "pcd", "stereo", "openni2" (the ObjectHandler's `sourceType` choices); nullopt otherwise.
std::optional<RgbdSourceType> parseRgbdSourceType(const std::string &name);

/// Everything needed to open any source; each type reads only its own fields.
struct RgbdSourceConfig {
    RgbdSourceType type = RgbdSourceType::Pcd;
    /// pcd: file or folder; stereo: a Middlebury scene, a folder of scenes or a recording
    /// of left/right images (StereoFolderSource); empty with leftDevice set: live camera.
    std::filesystem::path path;
    bool loop = true;                  ///< replay recordings forever
    std::filesystem::path calibration; ///< stereo: calibration file (empty: the folder's)
    std::string leftDevice;            ///< stereo live camera, e.g. /dev/video0
    std::string rightDevice;           ///< e.g. /dev/video1
    int numDisparities = 0;            ///< stereo search range, px; 0: the data's or 64
    float maxDepth = 5.0F;             ///< stereo: farther points are NaN, m
    std::string cyclopsOptions;        ///< stereo: "key=value:..." over the tuned Cyclops
    std::string device;                ///< openni2: URI, "#n" or .oni file; empty: first
};

/// Opens the source \a config describes; nullptr and *error (naming the file, folder or
/// device) when it cannot be opened.
std::unique_ptr<RgbdSource> openRgbdSource(const RgbdSourceConfig &config, std::string *error);

} // namespace quadrobot::vision
