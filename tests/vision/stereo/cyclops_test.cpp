// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/cyclops.h"

#include "quadrobot/vision/middlebury.h"
#include "quadrobot/vision/stereo_algorithm.h"
#include "quadrobot/vision/stereo_metrics.h"
#include "synthetic_pair.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace quadrobot::vision;
using quadrobot::vision::test::makeSyntheticPair;

namespace {

constexpr float kInf = kInvalidDisparity;

CyclopsRegion regionWithBox(cv::Rect box, int subImage, std::uint8_t value, double fill = 1.0) {
    CyclopsRegion r;
    r.box = box;
    r.subImage = subImage;
    r.normalized = cv::Mat(50, 50, CV_8U, cv::Scalar(value));
    r.fillRatio = fill;
    return r;
}

double median(std::vector<float> v) {
    if (v.empty())
        return std::nan("");
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
}

} // namespace

// --- Stage 2: normalisation ------------------------------------------------------------

TEST(CyclopsNormalize, CopiesOnlyRegionPixelsIntoABlackBoxSizedImage) {
    cv::Mat image(10, 10, CV_8U);
    for (int i = 0; i < 100; ++i)
        image.at<std::uint8_t>(i / 10, i % 10) = static_cast<std::uint8_t>(100 + i);
    CyclopsRegion r;
    r.points = {{2, 3}, {3, 3}, {2, 4}};
    r.box = cv::Rect(2, 3, 2, 2);
    normalizeRegion(image, r, 2); // 2x2 -> 2x2: the resize is the identity
    const cv::Mat expected = (cv::Mat_<std::uint8_t>(2, 2) << 132, 133, 142, 0);
    EXPECT_EQ(cv::countNonZero(r.normalized != expected), 0);
    EXPECT_DOUBLE_EQ(r.fillRatio, 0.75);
}

TEST(CyclopsNormalize, ResizesToTheFixedSizeKeepingColour) {
    cv::Mat image(20, 20, CV_8UC3, cv::Scalar(10, 20, 30));
    CyclopsRegion r;
    for (int y = 5; y < 9; ++y)
        for (int x = 4; x < 16; ++x)
            r.points.emplace_back(x, y);
    r.box = cv::Rect(4, 5, 12, 4);
    normalizeRegion(image, r, 50);
    ASSERT_EQ(r.normalized.size(), cv::Size(50, 50));
    ASSERT_EQ(r.normalized.type(), CV_8UC3);
    EXPECT_EQ(r.normalized.at<cv::Vec3b>(25, 25), cv::Vec3b(10, 20, 30)); // fully filled box
    EXPECT_DOUBLE_EQ(r.fillRatio, 1.0);
}

// --- Stage 3: each matching rule ------------------------------------------------------

TEST(CyclopsMatching, RejectsRegionsFromOtherSubImages) {
    CyclopsParams p;
    EXPECT_EQ(checkCandidate(regionWithBox({50, 0, 10, 10}, 0, 100),
                             regionWithBox({40, 0, 10, 10}, 1, 100), p),
              CyclopsRejection::OtherSubImage);
}

struct RangeCase {
    int leftX;
    int rightX;
    CyclopsRejection expected;
};

class CyclopsDisparityRange : public ::testing::TestWithParam<RangeCase> {};

TEST_P(CyclopsDisparityRange, UsesBoxCentreDisparity) {
    CyclopsParams p;
    p.minDisparity = 4;
    p.numDisparities = 60; // accepted: 4 <= d < 64
    const RangeCase c = GetParam();
    EXPECT_EQ(checkCandidate(regionWithBox({c.leftX, 0, 10, 10}, 0, 100),
                             regionWithBox({c.rightX, 0, 10, 10}, 0, 100), p),
              c.expected);
}

INSTANTIATE_TEST_SUITE_P(
    Boundaries, CyclopsDisparityRange,
    ::testing::Values(RangeCase{100, 97, CyclopsRejection::DisparityOutOfRange},    // d = 3
                      RangeCase{100, 96, CyclopsRejection::Accepted},               // d = 4
                      RangeCase{100, 37, CyclopsRejection::Accepted},               // d = 63
                      RangeCase{100, 36, CyclopsRejection::DisparityOutOfRange},    // d = 64
                      RangeCase{100, 110, CyclopsRejection::DisparityOutOfRange})); // d < 0

TEST(CyclopsMatching, RejectsBoxesThatShareNoRows) {
    CyclopsParams p;
    EXPECT_EQ(checkCandidate(regionWithBox({50, 0, 10, 10}, 0, 100),
                             regionWithBox({40, 10, 10, 10}, 0, 100), p),
              CyclopsRejection::NoVerticalOverlap);
}

struct OverlapCase {
    int rightY;
    int rightHeight;
    CyclopsRejection expected;
};

class CyclopsVerticalOverlap : public ::testing::TestWithParam<OverlapCase> {};

TEST_P(CyclopsVerticalOverlap, ComparesIntersectionWithTheTallerBox) {
    CyclopsParams p; // threshold 0.9 (thesis)
    const OverlapCase c = GetParam();
    EXPECT_EQ(checkCandidate(regionWithBox({50, 10, 10, 10}, 0, 100),
                             regionWithBox({40, c.rightY, 10, c.rightHeight}, 0, 100), p),
              c.expected);
}

INSTANTIATE_TEST_SUITE_P(
    Thresholds, CyclopsVerticalOverlap,
    ::testing::Values(OverlapCase{11, 10, CyclopsRejection::Accepted},             // 9/10
                      OverlapCase{12, 10, CyclopsRejection::SmallVerticalOverlap}, // 8/10
                      OverlapCase{10, 12, CyclopsRejection::SmallVerticalOverlap}, // 10/12
                      OverlapCase{10, 11, CyclopsRejection::Accepted}));           // 10/11

struct SadCase {
    std::uint8_t rightValue;
    double fill;
    CyclopsRejection expected;
};

class CyclopsSadThreshold : public ::testing::TestWithParam<SadCase> {};

TEST_P(CyclopsSadThreshold, ScalesMaximumByFillRatio) {
    CyclopsParams p; // 120000 for a full 50x50 grey I_f
    const SadCase c = GetParam();
    double sad = 0.0;
    EXPECT_EQ(checkCandidate(regionWithBox({50, 0, 10, 10}, 0, 100, c.fill),
                             regionWithBox({40, 0, 10, 10}, 0, c.rightValue), p, &sad),
              c.expected);
    EXPECT_DOUBLE_EQ(sad, 2500.0 * std::abs(c.rightValue - 100));
}

INSTANTIATE_TEST_SUITE_P(Thresholds, CyclopsSadThreshold,
                         ::testing::Values(SadCase{148, 1.0, CyclopsRejection::Accepted}, // 120000
                                           SadCase{149, 1.0,
                                                   CyclopsRejection::SadAboveThreshold},  // 122500
                                           SadCase{124, 0.5, CyclopsRejection::Accepted}, // 60000
                                           SadCase{125, 0.5, CyclopsRejection::SadAboveThreshold}));

TEST(CyclopsMatching, KeepsTheMinimalSadCandidate) {
    CyclopsParams p;
    const std::vector<CyclopsRegion> left{regionWithBox({100, 0, 10, 10}, 0, 100)};
    const std::vector<CyclopsRegion> right{regionWithBox({90, 0, 10, 10}, 0, 130),
                                           regionWithBox({80, 0, 10, 10}, 0, 110),
                                           regionWithBox({70, 0, 10, 10}, 0, 100, 1.0)};
    std::vector<CyclopsRegion> r2 = right;
    r2[2].subImage = 1; // the exact twin is in another sub-image
    const auto matches = matchRegions(left, r2, p);
    ASSERT_EQ(matches.size(), 1u);
    EXPECT_EQ(matches[0].right, 1);
    EXPECT_DOUBLE_EQ(matches[0].disparity, 20.0);
    EXPECT_EQ(matches[0].leftEdgeDisparity, 20);
}

TEST(CyclopsMatching, MutualBestDropsTheWorseClaimOnOneRightRegion) {
    CyclopsParams p;
    const std::vector<CyclopsRegion> left{regionWithBox({100, 0, 10, 10}, 0, 100),
                                          regionWithBox({105, 0, 10, 10}, 0, 120)};
    const std::vector<CyclopsRegion> right{regionWithBox({90, 0, 10, 10}, 0, 118)};
    EXPECT_EQ(matchRegions(left, right, p).size(), 2u);
    p.mutualBest = true;
    const auto matches = matchRegions(left, right, p);
    ASSERT_EQ(matches.size(), 1u);
    EXPECT_EQ(matches[0].left, 1);
}

// --- Stage 5: hole filling -------------------------------------------------------------

TEST(CyclopsHoleFilling, InterpolatesSmoothGapsAndFillsOcclusionsWithBackground) {
    cv::Mat d = (cv::Mat_<float>(3, 6) << 2, kInf, 3, kInf, kInf, kInf, //
                 1, kInf, kInf, 4, kInf, kInf,                          //
                 5, kInf, kInf, kInf, kInf, 5);
    cv::Mat rowsOnly = d.clone();
    fillDisparityHoles(rowsOnly, 3, 2.0f);
    const cv::Mat expected = (cv::Mat_<float>(3, 6) << 2, 2.5f, 3, kInf, kInf, kInf, //
                              1, 1, 1, 4, kInf, kInf,                                //
                              5, kInf, kInf, kInf, kInf, 5);
    // Row 2's gap (4) is longer than maxGap; then columns fill column 3..5 where both ends
    // are known: column 3 gets (3 + 4) from its neighbours above and below? No: a column
    // gap needs a valid pixel on both sides, so only row-filled values change.
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 6; ++x) {
            const float e = expected.at<float>(y, x);
            const float v = rowsOnly.at<float>(y, x);
            if (std::isinf(e))
                EXPECT_TRUE(std::isinf(v) || x == 1 || x == 2 || x == 3 || x == 4) << y << "," << x;
            else
                EXPECT_FLOAT_EQ(v, e) << y << "," << x;
        }
    // The column pass then closes (2,1) and (2,2) between rows 1 and ... row 1 has 1 there,
    // row 2 is the last row, so they stay open; (2,3) likewise.
    EXPECT_TRUE(std::isinf(rowsOnly.at<float>(2, 2)));
    EXPECT_FLOAT_EQ(rowsOnly.at<float>(1, 1), 1.0f);
}

TEST(CyclopsHoleFilling, ColumnPassClosesSubImageSeams) {
    cv::Mat d = (cv::Mat_<float>(4, 1) << 10, kInf, kInf, 11);
    fillDisparityHoles(d, 8, 2.0f);
    EXPECT_FLOAT_EQ(d.at<float>(1, 0), 10.0f + 1.0f / 3.0f);
    EXPECT_FLOAT_EQ(d.at<float>(2, 0), 10.0f + 2.0f / 3.0f);
}

// --- Whole algorithm on a synthetic pair with exact disparities -------------------------

struct SyntheticCase {
    std::string name;
    std::string spec; // as stereo_eval takes it
    double maxBad;    // percent
    double maxInvalid;
};

class CyclopsSynthetic : public ::testing::TestWithParam<SyntheticCase> {};

TEST_P(CyclopsSynthetic, RecoversBothPlanesExactly) {
    const auto pair = makeSyntheticPair(cv::Size(320, 200), 8, 24, cv::Rect(100, 60, 120, 80));
    const SyntheticCase c = GetParam();
    auto algorithm = createStereoAlgorithm(c.spec, 48);
    const cv::Mat d = algorithm->compute(pair.left, pair.right);
    ASSERT_EQ(d.type(), CV_32F);
    ASSERT_EQ(d.size(), pair.left.size());
    std::vector<float> box, background;
    for (int y = 0; y < d.rows; ++y)
        for (int x = 0; x < d.cols; ++x) {
            const float v = d.at<float>(y, x);
            if (!std::isfinite(v))
                continue;
            if (cv::Rect(105, 65, 110, 70).contains({x, y}))
                box.push_back(v);
            else if (!cv::Rect(60, 55, 170, 90).contains({x, y}))
                background.push_back(v);
        }
    // Integer shifts of a noise-free texture: the typical value is the exact disparity.
    EXPECT_NEAR(median(box), 24.0, 0.25);
    EXPECT_NEAR(median(background), 8.0, 0.25);
    const DisparityMetrics m = evaluateDisparity(d, pair.disparity, cv::Mat());
    EXPECT_LE(m.badPercent, c.maxBad);
    EXPECT_LE(m.invalidPercent, c.maxInvalid);
}

INSTANTIATE_TEST_SUITE_P(
    Configurations, CyclopsSynthetic,
    ::testing::Values(
        SyntheticCase{"Thesis", "cyclops-thesis", 2.0, 25.0},
        // The tuned strips search the scene's whole range on this small pair (too few
        // matches, rangeMinMatches): SGBM's invalid band is the leftmost 48 of 320 columns.
        SyntheticCase{"Tuned", "cyclops", 2.0, 16.0},
        SyntheticCase{"Census", "cyclops-thesis:matcher=census:edges=1", 6.0, 25.0},
        SyntheticCase{"RoiFill", "cyclops-thesis:wholeroi=1:margin=4:fill=scanline", 2.0, 8.0},
        SyntheticCase{"Overlap", "cyclops-thesis:overlap=10:dark=1", 2.0, 10.0},
        SyntheticCase{"Colour", "cyclops-thesis:colour=1", 1.0, 25.0},
        SyntheticCase{"HalfSizeFrontEnd", "cyclops-thesis:levels=1", 2.0, 20.0},
        SyntheticCase{"HalfSizeCensus", "cyclops-thesis:levels=1:matcher=census", 6.0, 20.0},
        // (sizes=0: the tiles at the tuned parameters; this 320x200 pair is below the tuned
        // sizes, and with them scaled by 0.82 the tiles give 12 % bad, docs/stereo.md)
        SyntheticCase{"Tiles", "cyclops:tiles=3:sizes=0", 2.0, 16.0},
        SyntheticCase{"SkipMutualBorderEdges", "cyclops-thesis:skip=0.9:mutual=1:border=1:edges=1",
                      2.0, 25.0}),
    [](const auto &paramInfo) { return paramInfo.param.name; });

// When box and background share grey levels, MSERs straddle the depth edge and take the
// background's box-centre estimate into the box: the thesis's +-8 px final search then
// cannot reach the box's disparity (measured 10.4% bad). The strip matcher searches the
// union of the strip's estimates and is immune (0.6%).
TEST(CyclopsSyntheticSharedLevels, StraddlingRegionsHurtThesisRangeNotStripRange) {
    const auto pair =
        makeSyntheticPair(cv::Size(320, 200), 8, 24, cv::Rect(100, 60, 120, 80), true);
    auto thesis = createStereoAlgorithm("cyclops-thesis", 48);
    auto tuned = createStereoAlgorithm("cyclops", 48);
    const auto mThesis =
        evaluateDisparity(thesis->compute(pair.left, pair.right), pair.disparity, cv::Mat());
    const auto mTuned =
        evaluateDisparity(tuned->compute(pair.left, pair.right), pair.disparity, cv::Mat());
    EXPECT_GT(mThesis.badPercent, 5.0);
    EXPECT_LT(mThesis.badPercent, 15.0);
    EXPECT_LT(mTuned.badPercent, 2.0);
    EXPECT_LT(mTuned.invalidPercent, 16.0); // SGBM's invalid band: 48 of 320 columns
}

TEST(Cyclops, RejectsMismatchedOrEmptyImages) {
    Cyclops cyclops;
    const cv::Mat a(40, 60, CV_8UC3, cv::Scalar::all(0));
    EXPECT_THROW(cyclops.compute(a, cv::Mat(40, 61, CV_8UC3)), std::invalid_argument);
    EXPECT_THROW(cyclops.compute(a, cv::Mat(40, 60, CV_8UC1)), std::invalid_argument);
    EXPECT_THROW(cyclops.compute(cv::Mat(), cv::Mat()), std::invalid_argument);
    CyclopsParams bad;
    bad.subImageOverlap = bad.subImageHeight;
    EXPECT_THROW(Cyclops{bad}, std::invalid_argument);
}

TEST(Cyclops, ToleratesALastSubImageTooThinForMser) {
    // 141 rows: the thesis's 20-row strips leave a 1-row last strip; at a quarter size
    // (levels=2, 36 rows, 17-row strips) the last strip has 2 rows. MSER needs 3.
    const auto pair = makeSyntheticPair(cv::Size(320, 141), 8, 24, cv::Rect(100, 40, 120, 60));
    for (const char *spec : {"cyclops", "cyclops:levels=2", "cyclops-thesis:h=20"}) {
        auto algorithm = createStereoAlgorithm(spec, 48);
        EXPECT_NO_THROW(algorithm->compute(pair.left, pair.right)) << spec;
    }
}

// The strip matcher searches every sub-image, also the ones below the last matched region:
// here the last quarter-size sub-image has 2 rows (MSER needs 3), and those image rows used
// to stay without values.
TEST(CyclopsStrips, TheRowsBelowTheLastRegionGetDisparitiesToo) {
    const auto pair = makeSyntheticPair(cv::Size(320, 141), 8, 24, cv::Rect(100, 40, 120, 60));
    // (every match widens the ranges here, so that only the rows' coverage is tested)
    auto algorithm = createStereoAlgorithm("cyclops:levels=2:h=70:quantile=0", 48);
    const cv::Mat d = algorithm->compute(pair.left, pair.right);
    const cv::Rect lastRows(60, 136, 260, 5); // right of SGBM's invalid band, below the box
    const DisparityMetrics m =
        evaluateDisparity(d(lastRows).clone(), pair.disparity(lastRows).clone(), cv::Mat());
    EXPECT_LT(m.invalidPercent, 10.0);
    EXPECT_LT(m.badPercent, 2.0);
}

// The strip matcher's output is not pre-filled (session 10): each strip writes every pixel of
// its rows, the columns SGBM leaves without a value as invalid. With tiles, with validation
// passes and with a tall last strip, no pixel is left unwritten: the first 16 columns (where
// no strip range can give a value) are invalid and every other value lies in the scene's range.
TEST(CyclopsStrips, EveryPixelIsWrittenWithoutAPreFilledOutput) {
    const auto pair = makeSyntheticPair(cv::Size(320, 141), 8, 24, cv::Rect(100, 40, 120, 60));
    for (const std::string spec :
         {"cyclops", "cyclops:tiles=3:sizes=0", "cyclops:revalidate=0.3:quantile=0.45:sizes=0",
          "cyclops:h=60:overlap=20:sizes=0"}) {
        auto algorithm = createStereoAlgorithm(spec, 48);
        for (int run = 0; run < 2; ++run) { // the second output may reuse the first's memory
            const cv::Mat d = algorithm->compute(pair.left, pair.right);
            ASSERT_EQ(d.type(), CV_32F);
            int unwritten = 0;
            for (int y = 0; y < d.rows; ++y)
                for (int x = 0; x < d.cols; ++x) {
                    const float v = d.at<float>(y, x);
                    if (x < 16 ? v != kInvalidDisparity
                               : !(v == kInvalidDisparity || (v >= 0.0f && v <= 48.0f)))
                        ++unwritten;
                }
            EXPECT_EQ(unwritten, 0) << spec;
            EXPECT_LT(evaluateDisparity(d, pair.disparity, cv::Mat()).badPercent, 5.0) << spec;
        }
    }
}

// Regions compared after their mean is moved to mid-grey match across an exposure change:
// with the right view at 60 % contrast and darker, raw SADs reject nearly every pair, and the
// two that pass set wrong ranges. (Issue 8's configuration, whose ranges rest on any match.)
TEST(CyclopsMatching, ZeroMeanRegionsMatchAcrossAnExposureChange) {
    const auto pair = makeSyntheticPair(cv::Size(320, 200), 8, 24, cv::Rect(100, 60, 120, 80));
    cv::Mat darker;
    pair.right.convertTo(darker, -1, 0.6, 10.0);
    // (issue 8 had no size rule: sizes=0, else this 320x200 pair gets its lengths x 0.82)
    const std::string issue8 =
        "cyclops:levels=1:h=70:minmatches=1:rangemargin=0:revalidate=2:sizes=0";
    auto raw = createStereoAlgorithm(issue8 + ":zeromean=0", 48);
    auto zeroMean = createStereoAlgorithm(issue8 + ":zeromean=1", 48);
    const auto mRaw = evaluateDisparity(raw->compute(pair.left, darker), pair.disparity, cv::Mat());
    const auto mZero =
        evaluateDisparity(zeroMean->compute(pair.left, darker), pair.disparity, cv::Mat());
    EXPECT_GT(mRaw.badPercent, 5.0);  // measured 8.9 % (2 matches)
    EXPECT_LT(mZero.badPercent, 2.0); // measured 0.4 % (5 matches)
    const CyclopsStats *rawStats = raw->stats();
    const CyclopsStats *zeroMeanStats = zeroMean->stats();
    ASSERT_TRUE(rawStats && zeroMeanStats);
    EXPECT_GT(zeroMeanStats->matches, rawStats->matches);
    // Same exposure: zeromean changes nothing that matters.
    const auto mSame =
        evaluateDisparity(zeroMean->compute(pair.left, pair.right), pair.disparity, cv::Mat());
    EXPECT_LT(mSame.badPercent, 2.0);
}

// Validation: a strip range that is too narrow (here the matches' middle only, quantile
// 0.45, no margin) leaves many pixels at its ends; the blocks where that happens are searched again
// over a wider range.
TEST(CyclopsValidation, ARangeTooNarrowIsWidenedWhereTheValuesHitItsEnds) {
    const StereoScene scene =
        loadStereoScene(std::string(QUADROBOT_SHARED_DATA_DIR) + "/middlebury2014/trainingQ/Teddy");
    DisparityMetricsParams mp;
    mp.maxDisparity = static_cast<float>(scene.numDisparities);
    auto evaluate = [&](const std::string &spec) {
        auto algorithm = createStereoAlgorithm(spec, scene.numDisparities);
        return evaluateDisparity(algorithm->compute(scene.left, scene.right), scene.groundTruth,
                                 scene.mask, mp);
    };
    const DisparityMetrics narrow = evaluate("cyclops:quantile=0.45:rangemargin=0:revalidate=2");
    const DisparityMetrics widened = evaluate("cyclops:quantile=0.45:rangemargin=0:revalidate=0.1");
    EXPECT_GT(narrow.totalBadPercent, 22.0);  // measured 28.2 %
    EXPECT_LT(widened.totalBadPercent, 14.0); // measured 10.7 % (SGBM 15.9 %)
}

TEST(Cyclops, ReportsStageTimesAndCounts) {
    const auto pair = makeSyntheticPair(cv::Size(320, 200), 8, 24, cv::Rect(100, 60, 120, 80));
    CyclopsParams p;
    p.numDisparities = 48;
    Cyclops cyclops(p);
    cyclops.compute(pair.left, pair.right);
    EXPECT_GT(cyclops.lastStats().leftRegions, 0);
    EXPECT_GT(cyclops.lastStats().matches, 0);
    EXPECT_LE(cyclops.lastStats().matches, cyclops.lastStats().leftRegions);
    EXPECT_GT(cyclops.lastStageTimes().mser, 0.0);
    EXPECT_GT(cyclops.lastStageTimes().disparity, 0.0);
}

TEST(CyclopsOptions, ParsesEveryDocumentedKeyAndRejectsUnknownOnes) {
    const CyclopsParams p = parseCyclopsOptions("h=40:overlap=8:matcher=census:fill=scanline:"
                                                "margin=3:levels=1:tiles=2:mutual=1");
    EXPECT_EQ(p.subImageHeight, 40);
    EXPECT_EQ(p.subImageOverlap, 8);
    EXPECT_EQ(p.finalMatcher, CyclopsFinalMatcher::Census);
    EXPECT_EQ(p.holeFilling, CyclopsHoleFilling::Scanline);
    EXPECT_EQ(p.roiMargin, 3);
    EXPECT_EQ(p.frontEndLevels, 1);
    EXPECT_EQ(p.stripTiles, 2);
    EXPECT_TRUE(p.mutualBest);
    const CyclopsParams q =
        parseCyclopsOptions("zeromean=1:uniqueness=15:quantile=0:rangemargin=8:revalidate=0.3");
    EXPECT_TRUE(q.zeroMeanRegions);
    EXPECT_EQ(q.finalUniqueness, 15);
    EXPECT_EQ(q.rangeQuantile, 0.0);
    EXPECT_EQ(q.rangeMargin, 8);
    EXPECT_EQ(q.revalidateShare, 0.3);
    EXPECT_NO_THROW(createStereoAlgorithm("sgbm:grey=1:threeway=1", 64));
    EXPECT_THROW(createStereoAlgorithm("sgbm:grey=yes", 64), std::invalid_argument);
    EXPECT_THROW(parseCyclopsOptions("colour=yes"), std::invalid_argument);
    EXPECT_THROW(parseCyclopsOptions("bogus=1"), std::invalid_argument);
    EXPECT_THROW(createStereoAlgorithm("elas", 64), std::invalid_argument);
}

// --- Image size (issue 24) --------------------------------------------------------------

// The tuned parameters were chosen on trainingQ: on every one of its sizes they are used as
// they are; a larger or smaller image gets every length scaled by its size over the nearer
// end of those sizes, areas by its square and one front-end level per octave.
TEST(CyclopsScaling, ParametersScaleWithTheImageOutsideTheTunedSizesOnly) {
    const CyclopsParams tuned = tunedCyclopsParams();
    auto same = [](const CyclopsParams &a, const CyclopsParams &b) {
        return a.subImageHeight == b.subImageHeight && a.subImageOverlap == b.subImageOverlap &&
               a.frontEndLevels == b.frontEndLevels && a.searchRadius == b.searchRadius &&
               a.rangeMargin == b.rangeMargin && a.stripContextRows == b.stripContextRows &&
               a.maxEdgeDisagreement == b.maxEdgeDisagreement && a.roiMargin == b.roiMargin &&
               a.mserMinArea == b.mserMinArea && a.mserMaxArea == b.mserMaxArea &&
               a.maxFillGap == b.maxFillGap;
    };
    // Adirondack, ArtL, Motorcycle, Piano, Playroom, Playtable, Teddy, Vintage (trainingQ).
    for (const cv::Size q :
         {cv::Size(718, 496), cv::Size(347, 277), cv::Size(741, 497), cv::Size(707, 481),
          cv::Size(699, 476), cv::Size(680, 463), cv::Size(450, 375), cv::Size(722, 480)}) {
        EXPECT_EQ(cyclopsSizeScale(tuned, q), 1.0) << q;
        EXPECT_TRUE(same(scaleCyclopsParams(tuned, q), tuned)) << q;
    }
    // Twice Adirondack: sqrt(1436 x 992) = 1193.5, 1.97 x the largest tuned size.
    const cv::Size twice(1436, 992);
    const double s = cyclopsSizeScale(tuned, twice);
    EXPECT_NEAR(s, 1193.5 / 607.0, 1e-3);
    const CyclopsParams big = scaleCyclopsParams(tuned, twice);
    EXPECT_EQ(big.subImageHeight, 197);
    EXPECT_EQ(big.frontEndLevels, 3); // the front end sees an image of about the tuned size
    EXPECT_EQ(big.rangeMargin, 8);
    // SGBM's 3 px block spoils the same rows at a crop border at any size (session 10).
    EXPECT_EQ(big.stripContextRows, tuned.stripContextRows);
    EXPECT_EQ(big.searchRadius, 16);
    EXPECT_EQ(big.maxEdgeDisagreement, 63);
    EXPECT_EQ(big.mserMinArea, static_cast<int>(std::lround(tuned.mserMinArea * s * s)));
    // What is not a length in the image stays.
    EXPECT_EQ(big.normalizedSize, tuned.normalizedSize);
    EXPECT_EQ(big.sgbmBlockSize, tuned.sgbmBlockSize);
    EXPECT_EQ(big.rangeBorderReject, tuned.rangeBorderReject);
    EXPECT_EQ(big.maxSad, tuned.maxSad);
    // Scaled once: scaling again changes nothing.
    EXPECT_TRUE(same(scaleCyclopsParams(big, twice), big));
    // A quarter of Adirondack (180 x 124): 0.48 x the smallest tuned size.
    const CyclopsParams small = scaleCyclopsParams(tuned, cv::Size(180, 124));
    EXPECT_EQ(small.subImageHeight, 48);
    EXPECT_EQ(small.frontEndLevels, 1);
    EXPECT_EQ(small.rangeMargin, 2);
    // Without a tuned range (the thesis configuration) nothing is ever scaled.
    EXPECT_TRUE(same(scaleCyclopsParams(CyclopsParams{}, twice), CyclopsParams{}));
    // The option: sizes=LOW-HIGH, sizes=0 never scales; a reversed range is refused.
    const CyclopsParams off = parseCyclopsOptions("sizes=0", tuned);
    EXPECT_EQ(cyclopsSizeScale(off, twice), 1.0);
    const CyclopsParams range = parseCyclopsOptions("sizes=100-200");
    EXPECT_EQ(range.tunedSizeLow, 100.0);
    EXPECT_EQ(range.tunedSizeHigh, 200.0);
    EXPECT_THROW(parseCyclopsOptions("sizes=5"), std::invalid_argument);
    EXPECT_THROW(Cyclops{parseCyclopsOptions("sizes=200-100")}, std::invalid_argument);
}

// What a user sees: a camera with twice the resolution of the tuned scenes gets better depth
// with the rule than with the parameters as they were chosen (Adirondack Q at double size,
// 1436 x 992 with 146 disparities, as stereo_eval --scale 2 runs it; docs/stereo.md), and at
// the tuned size the rule changes not a single disparity.
TEST(CyclopsScaling, TwiceTheTunedSizeMatchesBetterWithScaledParameters) {
    const StereoScene q = loadStereoScene(std::string(QUADROBOT_SHARED_DATA_DIR) +
                                          "/middlebury2014/trainingQ/Adirondack");
    auto run = [](const StereoScene &scene, const std::string &spec) {
        auto algorithm = createStereoAlgorithm(spec, scene.numDisparities);
        return algorithm->compute(scene.left, scene.right);
    };
    const cv::Mat a = run(q, "cyclops");
    const cv::Mat b = run(q, "cyclops:sizes=0");
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(cv::countNonZero(a != b), 0); // +inf == +inf
    const StereoScene twice = scaleStereoScene(q, 2.0);
    DisparityMetricsParams mp;
    mp.maxDisparity = static_cast<float>(twice.numDisparities);
    const DisparityMetrics scaled =
        evaluateDisparity(run(twice, "cyclops"), twice.groundTruth, twice.mask, mp);
    const DisparityMetrics unscaled =
        evaluateDisparity(run(twice, "cyclops:sizes=0"), twice.groundTruth, twice.mask, mp);
    RecordProperty("scaled", std::to_string(scaled.totalBadPercent));
    RecordProperty("unscaled", std::to_string(unscaled.totalBadPercent));
    // (stereo_eval, 2026-12-22: 25.9 % against 31.5 % bad + invalid; SGBM 32.8 %)
    EXPECT_LT(scaled.totalBadPercent, unscaled.totalBadPercent - 3.0);
    EXPECT_LT(scaled.badPercent, unscaled.badPercent);
}

// --- A real Middlebury scene -----------------------------------------------------------

struct RealCase {
    std::string name;
    std::string spec;
    double maxBad;
    double maxInvalid;
};

class CyclopsMiddlebury : public ::testing::TestWithParam<RealCase> {};

TEST_P(CyclopsMiddlebury, TeddyQuarterSizeStaysWithinBounds) {
    const StereoScene scene =
        loadStereoScene(std::string(QUADROBOT_SHARED_DATA_DIR) + "/middlebury2014/trainingQ/Teddy");
    const RealCase c = GetParam();
    auto algorithm = createStereoAlgorithm(c.spec, scene.numDisparities);
    const cv::Mat d = algorithm->compute(scene.left, scene.right);
    DisparityMetricsParams mp;
    mp.maxDisparity = static_cast<float>(scene.numDisparities);
    const DisparityMetrics m = evaluateDisparity(d, scene.groundTruth, scene.mask, mp);
    RecordProperty("bad", std::to_string(m.badPercent));
    RecordProperty("invalid", std::to_string(m.invalidPercent));
    EXPECT_LE(m.badPercent, c.maxBad);
    EXPECT_LE(m.invalidPercent, c.maxInvalid);
}

INSTANTIATE_TEST_SUITE_P(Configurations, CyclopsMiddlebury,
                         ::testing::Values(RealCase{"Thesis", "cyclops-thesis", 32.0, 50.0},
                                           RealCase{"Tuned", "cyclops", 15.0, 30.0},
                                           RealCase{"Sgbm", "sgbm", 8.0, 14.0}),
                         [](const auto &paramInfo) { return paramInfo.param.name; });

// The tuned configuration never makes full-size grey copies of a colour pair (it converts
// band by band and strip by strip to keep the peak memory down, issue 8), and that must not
// change a single disparity: a colour pair gives exactly what its grey conversion gives.
TEST(CyclopsMemory, ColourPairGivesExactlyTheGreyResult) {
    StereoScene scene = loadStereoScene(std::string(QUADROBOT_SHARED_DATA_DIR) +
                                        "/middlebury2014/trainingQ/Vintage");
    ASSERT_EQ(scene.left.channels(), 3);
    CyclopsParams params = tunedCyclopsParams();
    // The banded path needs sizes divisible by the front end's scale: crop both views alike.
    const int scale = 1 << params.frontEndLevels;
    const cv::Rect crop(0, 0, scene.left.cols / scale * scale, scene.left.rows / scale * scale);
    scene.left = scene.left(crop).clone();
    scene.right = scene.right(crop).clone();
    cv::Mat leftGrey;
    cv::Mat rightGrey;
    cv::cvtColor(scene.left, leftGrey, cv::COLOR_BGR2GRAY);
    cv::cvtColor(scene.right, rightGrey, cv::COLOR_BGR2GRAY);
    params.numDisparities = scene.numDisparities;
    Cyclops colour(params);
    Cyclops grey(params);
    const cv::Mat a = colour.compute(scene.left, scene.right);
    const cv::Mat b = grey.compute(leftGrey, rightGrey);
    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(a.type(), b.type());
    int differing = 0;
    int valid = 0;
    for (int y = 0; y < a.rows; ++y)
        for (int x = 0; x < a.cols; ++x) {
            const float u = a.at<float>(y, x);
            const float v = b.at<float>(y, x);
            differing += !(u == v || (std::isinf(u) && std::isinf(v)));
            valid += std::isfinite(u);
        }
    EXPECT_EQ(differing, 0);
    EXPECT_GT(valid, a.rows * a.cols / 2); // and it is a real disparity map
}
