// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <opencv2/core.hpp>

#include <limits>

namespace quadrobot::vision {

/// Disparity value meaning "no estimate" in every CV_32F disparity map of this library
/// (the Middlebury convention: +infinity).
inline constexpr float kInvalidDisparity = std::numeric_limits<float>::infinity();

/// Options of evaluateDisparity().
struct DisparityMetricsParams {
    /// A valid pixel is bad when |d - gt| > badThreshold, in pixels. 2.0 as in thesis 5.5.1.
    float badThreshold = 2.0f;
    /// When > 0, valid estimates are clipped to [0, maxDisparity] before comparison, as the
    /// Middlebury evaldisp tool does with the scene's ndisp. Pixels.
    float maxDisparity = 0.0f;
    /// Round estimates to integers first (Middlebury "isint" scenes).
    bool roundDisparity = false;
};

/// Quality of one disparity map against ground truth (issue 8 convention, thesis table 5.5).
struct DisparityMetrics {
    int evaluated = 0;            ///< pixels with mask == 255 and finite ground truth
    int valid = 0;                ///< evaluated pixels where the algorithm produced a finite value
    int bad = 0;                  ///< valid pixels with |error| > badThreshold
    double badPercent = 0.0;      ///< 100 * bad / valid (0 when nothing is valid)
    double invalidPercent = 0.0;  ///< 100 * (evaluated - valid) / evaluated
    double totalBadPercent = 0.0; ///< 100 * (bad + evaluated - valid) / evaluated
    double avgBadError = 0.0;     ///< mean |error| over the bad pixels, pixels
    double avgError = 0.0;        ///< mean |error| over the valid pixels, pixels
};

/// Compares `disparity` (CV_32F, kInvalidDisparity or any non-finite value = no estimate)
/// with `groundTruth` (CV_32F, non-finite = unknown) over the pixels where `mask` (CV_8U) is
/// 255; an empty mask evaluates every pixel with known ground truth. Throws
/// std::invalid_argument when sizes or types differ.
DisparityMetrics evaluateDisparity(const cv::Mat &disparity, const cv::Mat &groundTruth,
                                   const cv::Mat &mask, const DisparityMetricsParams &params = {});

} // namespace quadrobot::vision
