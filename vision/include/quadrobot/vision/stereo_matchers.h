// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

namespace quadrobot::vision {

/// OpenCV semi-global block matching configured as the thesis compared against (5.5.1):
/// the Middlebury/OpenCV-sample parameter set with full DP off.
struct SgbmParams {
    int minDisparity = 0;        ///< pixels
    int numDisparities = 64;     ///< pixels; rounded up to a multiple of 16 (SGBM requirement)
    int blockSize = 3;           ///< pixels; 3 as in the issue's reference run
    int disp12MaxDiff = 1;       ///< left-right check tolerance, pixels
    int preFilterCap = 63;       ///< OpenCV sample value (the maximum SGBM accepts)
    int uniquenessRatio = 10;    ///< percent; OpenCV sample value
    int speckleWindowSize = 100; ///< pixels; OpenCV sample value
    int speckleRange = 32;       ///< disparity units x16; OpenCV sample value
    bool fullDp = false;         ///< thesis 5.5.1: the faster 5-direction mode
};

/// P1 = 8 * channels * blockSize^2 and P2 = 32 * channels * blockSize^2: the smoothness
/// penalties of the OpenCV stereo_match sample, which the Middlebury SGBM entries use.
cv::Ptr<cv::StereoSGBM> createSgbm(const SgbmParams &params, int channels);

/// Runs `matcher` on a rectified pair and returns CV_32F disparities in pixels with
/// kInvalidDisparity where SGBM/BM found none.
cv::Mat computeDisparityFloat(cv::StereoMatcher &matcher, const cv::Mat &left,
                              const cv::Mat &right);

/// The StereoBM reference: grey images, blockSize 15 pixels (OpenCV sample), the
/// same range, texture threshold 10, uniqueness 15, speckle 100/32.
cv::Ptr<cv::StereoBM> createBm(int numDisparities);

} // namespace quadrobot::vision
