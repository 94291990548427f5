// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace quadrobot::vision {

/// One frame of an exposure-bracketed stack.
struct BracketedFrame {
    std::string file; ///< file name inside the stack folder
    cv::Mat image;    ///< CV_8UC3 (BGR) as stored
    double shutter;   ///< exposure time, seconds
};

/// Loads a Debevec-style stack: `folder`/image_list.txt lines "<file> <exposure> ..." (the
/// second column is the relative exposure, here the shutter time in seconds; '#' comments).
/// Throws std::runtime_error naming the file on a missing or unreadable entry.
std::vector<BracketedFrame> loadBracketedStack(const std::string &folder);

/// Pixels valid in every frame (CV_8UC1, 255 = valid): the Memorial scans mark shifted
/// border areas pure blue (B=255, G=0, R=0), which must not be measured.
cv::Mat stackValidMask(const std::vector<BracketedFrame> &stack);

/// A radiance map and the camera's inverse response recovered from a stack.
struct RadianceEstimate {
    cv::Mat radiance;        ///< CV_32FC1, relative radiance (units of inverseResponse / s)
    cv::Mat inverseResponse; ///< 256x1 CV_32FC1: exposure producing each grey level
};

/// Recovers the grey-level response (Debevec & Malik 1997, cv::CalibrateDebevec) and merges
/// the radiance map (cv::MergeDebevec) from every frame except `excludeIndex` (-1 = use all),
/// so a held-out frame can be predicted by the simulator without having been seen.
RadianceEstimate estimateRadiance(const std::vector<BracketedFrame> &stack, int excludeIndex = -1);

} // namespace quadrobot::vision
