// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/stereo_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace quadrobot::vision {

DisparityMetrics evaluateDisparity(const cv::Mat &disparity, const cv::Mat &groundTruth,
                                   const cv::Mat &mask, const DisparityMetricsParams &params) {
    if (disparity.type() != CV_32FC1 || groundTruth.type() != CV_32FC1)
        throw std::invalid_argument("evaluateDisparity: disparity and ground truth must be CV_32F");
    if (disparity.size() != groundTruth.size())
        throw std::invalid_argument("evaluateDisparity: disparity and ground truth sizes differ");
    if (!mask.empty() && (mask.type() != CV_8UC1 || mask.size() != groundTruth.size()))
        throw std::invalid_argument("evaluateDisparity: mask must be CV_8U of the GT's size");

    DisparityMetrics m;
    double badErrorSum = 0.0;
    double errorSum = 0.0;
    for (int y = 0; y < groundTruth.rows; ++y) {
        const float *gt = groundTruth.ptr<float>(y);
        const float *d = disparity.ptr<float>(y);
        const std::uint8_t *mk = mask.empty() ? nullptr : mask.ptr<std::uint8_t>(y);
        for (int x = 0; x < groundTruth.cols; ++x) {
            if (!std::isfinite(gt[x]) || (mk && mk[x] != 255))
                continue;
            ++m.evaluated;
            float value = d[x];
            if (!std::isfinite(value))
                continue;
            ++m.valid;
            // Same post-processing as Middlebury evaldisp (EVAL_NOTES.md step 3).
            if (params.maxDisparity > 0.0f)
                value = std::clamp(value, 0.0f, params.maxDisparity);
            if (params.roundDisparity)
                value = std::round(value);
            const double error = std::abs(static_cast<double>(value) - static_cast<double>(gt[x]));
            errorSum += error;
            if (error > static_cast<double>(params.badThreshold)) {
                ++m.bad;
                badErrorSum += error;
            }
        }
    }
    if (m.valid > 0) {
        m.badPercent = 100.0 * m.bad / m.valid;
        m.avgError = errorSum / m.valid;
    }
    if (m.bad > 0)
        m.avgBadError = badErrorSum / m.bad;
    if (m.evaluated > 0) {
        m.invalidPercent = 100.0 * (m.evaluated - m.valid) / m.evaluated;
        m.totalBadPercent = 100.0 * (m.bad + m.evaluated - m.valid) / m.evaluated;
    }
    return m;
}

} // namespace quadrobot::vision
