// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/stereo_matchers.h"

#include "quadrobot/vision/stereo_metrics.h"

namespace quadrobot::vision {
namespace {

int roundUpTo16(int value) {
    return std::max(16, (value + 15) / 16 * 16);
}

} // namespace

cv::Ptr<cv::StereoSGBM> createSgbm(const SgbmParams &params, int channels) {
    const int area = params.blockSize * params.blockSize;
    return cv::StereoSGBM::create(
        params.minDisparity, roundUpTo16(params.numDisparities), params.blockSize,
        8 * channels * area, 32 * channels * area, params.disp12MaxDiff, params.preFilterCap,
        params.uniquenessRatio, params.speckleWindowSize, params.speckleRange,
        params.fullDp ? cv::StereoSGBM::MODE_HH : cv::StereoSGBM::MODE_SGBM);
}

cv::Ptr<cv::StereoBM> createBm(int numDisparities) {
    auto bm = cv::StereoBM::create(roundUpTo16(numDisparities), 15);
    bm->setTextureThreshold(10);
    bm->setUniquenessRatio(15);
    bm->setSpeckleWindowSize(100);
    bm->setSpeckleRange(32);
    return bm;
}

cv::Mat computeDisparityFloat(cv::StereoMatcher &matcher, const cv::Mat &left,
                              const cv::Mat &right) {
    cv::Mat fixedPoint;
    matcher.compute(left, right, fixedPoint);
    // SGBM/BM return 16 x disparity in CV_16S; anything below minDisparity means "none".
    const int invalidBelow = matcher.getMinDisparity() * 16;
    cv::Mat disparity(fixedPoint.size(), CV_32F);
    for (int y = 0; y < fixedPoint.rows; ++y) {
        const short *in = fixedPoint.ptr<short>(y);
        float *out = disparity.ptr<float>(y);
        for (int x = 0; x < fixedPoint.cols; ++x)
            out[x] = in[x] < invalidBelow ? kInvalidDisparity : in[x] / 16.0f;
    }
    return disparity;
}

} // namespace quadrobot::vision
