// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/stereo_metrics.h"

#include <gtest/gtest.h>

using namespace quadrobot::vision;

namespace {

constexpr float kInf = kInvalidDisparity;

} // namespace

// Hand-made 2x4 case. Row 0: GT 10 everywhere; estimates 10 (ok), 13 (bad, err 3), inf
// (invalid), 11.5 (ok). Row 1: GT unknown, 20, 20, 20 with mask 255, 128, 255, 0; estimates
// 0, 25 (bad, err 5) at a masked-out pixel, 23 (bad, err 3), 0 at a mask-0 pixel.
TEST(DisparityMetrics, CountsBadInvalidAndErrorsOnHandMadeGroundTruth) {
    const cv::Mat gt = (cv::Mat_<float>(2, 4) << 10, 10, 10, 10, kInf, 20, 20, 20);
    const cv::Mat d = (cv::Mat_<float>(2, 4) << 10, 13, kInf, 11.5f, 0, 25, 23, 0);
    const cv::Mat mask = (cv::Mat_<std::uint8_t>(2, 4) << 255, 255, 255, 255, 255, 128, 255, 0);
    const DisparityMetrics m = evaluateDisparity(d, gt, mask);
    EXPECT_EQ(m.evaluated, 5); // 4 in row 0 + (1,2)
    EXPECT_EQ(m.valid, 4);
    EXPECT_EQ(m.bad, 2);
    EXPECT_DOUBLE_EQ(m.badPercent, 50.0);
    EXPECT_DOUBLE_EQ(m.invalidPercent, 20.0);
    EXPECT_DOUBLE_EQ(m.totalBadPercent, 60.0);
    EXPECT_DOUBLE_EQ(m.avgBadError, 3.0);
    EXPECT_DOUBLE_EQ(m.avgError, (0.0 + 3.0 + 1.5 + 3.0) / 4.0);
}

TEST(DisparityMetrics, EmptyMaskEvaluatesEveryKnownPixel) {
    const cv::Mat gt = (cv::Mat_<float>(1, 3) << 1, kInf, 3);
    const cv::Mat d = (cv::Mat_<float>(1, 3) << 1, 1, 6);
    const DisparityMetrics m = evaluateDisparity(d, gt, cv::Mat());
    EXPECT_EQ(m.evaluated, 2);
    EXPECT_EQ(m.bad, 1);
    EXPECT_DOUBLE_EQ(m.avgBadError, 3.0);
}

TEST(DisparityMetrics, ThresholdIsStrictlyGreaterThan) {
    const cv::Mat gt = (cv::Mat_<float>(1, 2) << 5, 5);
    const cv::Mat d = (cv::Mat_<float>(1, 2) << 7, 7.01f);
    EXPECT_EQ(evaluateDisparity(d, gt, cv::Mat()).bad, 1);
}

TEST(DisparityMetrics, ClipsAndRoundsLikeMiddleburyEvaldisp) {
    const cv::Mat gt = (cv::Mat_<float>(1, 3) << 60, 0, 4);
    const cv::Mat d = (cv::Mat_<float>(1, 3) << 500, -9, 6.4f);
    DisparityMetricsParams p;
    p.maxDisparity = 64;
    p.roundDisparity = true;
    const DisparityMetrics m = evaluateDisparity(d, gt, cv::Mat(), p);
    EXPECT_EQ(m.bad, 1); // 500 -> 64 (err 4); -9 -> 0 (ok); 6.4 -> 6 (ok, err 2)
    EXPECT_DOUBLE_EQ(m.avgBadError, 4.0);
}

TEST(DisparityMetrics, RejectsMismatchedSizes) {
    EXPECT_THROW(evaluateDisparity(cv::Mat(2, 2, CV_32F), cv::Mat(2, 3, CV_32F), cv::Mat()),
                 std::invalid_argument);
    EXPECT_THROW(
        evaluateDisparity(cv::Mat(2, 2, CV_32F), cv::Mat(2, 2, CV_32F), cv::Mat(3, 3, CV_8U)),
        std::invalid_argument);
}
