// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <opencv2/core.hpp>

#include <filesystem>

namespace quadrobot::vision {

/// Reads a Portable Float Map ("Pf" grey or "PF" colour, 32-bit IEEE floats).
/// The scale's sign gives the byte order (negative = little endian, positive = big endian);
/// both are decoded on any host. PFM stores rows bottom-to-top; the returned CV_32FC1 /
/// CV_32FC3 matrix is top-to-bottom like every other image. Throws std::runtime_error whose
/// message names the file for a missing/unreadable file, a bad header, a zero or non-finite
/// scale, or a truncated body.
cv::Mat readPfm(const std::filesystem::path &file);

/// Writes a CV_32FC1 or CV_32FC3 matrix as PFM in the requested byte order (scale -1 when
/// littleEndian, +1 otherwise). Throws std::runtime_error naming the file on failure.
void writePfm(const std::filesystem::path &file, const cv::Mat &image, bool littleEndian = true);

} // namespace quadrobot::vision
