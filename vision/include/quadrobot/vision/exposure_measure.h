// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <opencv2/core.hpp>

#include <array>

namespace quadrobot::vision {

/// Exposure statistics of one 8-bit frame (thesis 4.2.2).
struct ExposureStats {
    /// Histogram mass centre H_ct of eq. 4.6, in grey levels [0, 255]; 0 when no pixel counted.
    double hct = 0.0;
    /// Fraction [0, 1] of counted pixels at level 255 (clipped highlights).
    double clippedHigh = 0.0;
    /// Fraction [0, 1] of counted pixels at level 0 (clipped shadows).
    double clippedLow = 0.0;
    /// Number of pixels counted (inside the mask).
    int pixels = 0;
    /// The 256-bin histogram H(i) of eq. 4.6 (pixel counts).
    std::array<double, 256> histogram{};
};

/// Computes H_ct (thesis eq. 4.6) of an 8-bit image, CV_8UC1 or CV_8UC3 (BGR, converted to
/// grey with the ITU-R 601 weights of cv::cvtColor). `mask` (CV_8UC1, same size, non-zero = use)
/// restricts the measurement to a region of interest supplied by higher-level vision, e.g. the
/// table region; an empty mask measures the whole image. Throws cv::Exception on bad input.
ExposureStats measureExposure(cv::InputArray image, cv::InputArray mask = cv::noArray());

} // namespace quadrobot::vision
