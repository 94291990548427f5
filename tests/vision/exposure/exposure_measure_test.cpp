// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/exposure_measure.h"

#include <gtest/gtest.h>

using namespace quadrobot::vision;

TEST(ExposureMeasure, UniformImageHasItsLevelAsMassCentre) {
    const cv::Mat image(48, 64, CV_8UC1, cv::Scalar(100));
    const ExposureStats stats = measureExposure(image);
    EXPECT_DOUBLE_EQ(stats.hct, 100.0);
    EXPECT_EQ(stats.pixels, 48 * 64);
    EXPECT_DOUBLE_EQ(stats.histogram[100], 48.0 * 64.0);
    EXPECT_DOUBLE_EQ(stats.clippedHigh, 0.0);
}

TEST(ExposureMeasure, MassCentreIsTheHistogramWeightedMean) {
    // Eq. 4.6 with a known answer: a quarter at 0, a quarter at 255, half at 64.
    cv::Mat image(40, 40, CV_8UC1, cv::Scalar(64));
    image(cv::Rect(0, 0, 40, 10)).setTo(0);
    image(cv::Rect(0, 10, 40, 10)).setTo(255);
    const ExposureStats stats = measureExposure(image);
    EXPECT_DOUBLE_EQ(stats.hct, (0.0 * 400 + 255.0 * 400 + 64.0 * 800) / 1600.0);
    EXPECT_DOUBLE_EQ(stats.clippedHigh, 0.25);
    EXPECT_DOUBLE_EQ(stats.clippedLow, 0.25);
}

TEST(ExposureMeasure, MaskRestrictsTheMeasurementToTheRegion) {
    // Thesis 4.2.2: bright sky over a shaded table; the mask selects the table.
    cv::Mat image(60, 80, CV_8UC1, cv::Scalar(250));
    image(cv::Rect(0, 30, 80, 30)).setTo(40);
    cv::Mat table(image.size(), CV_8UC1, cv::Scalar(0));
    table(cv::Rect(0, 30, 80, 30)).setTo(255);
    EXPECT_DOUBLE_EQ(measureExposure(image).hct, 145.0);
    const ExposureStats masked = measureExposure(image, table);
    EXPECT_DOUBLE_EQ(masked.hct, 40.0);
    EXPECT_EQ(masked.pixels, 80 * 30);
}

TEST(ExposureMeasure, EmptyMaskRegionCountsNothing) {
    const cv::Mat image(10, 10, CV_8UC1, cv::Scalar(77));
    const cv::Mat none(image.size(), CV_8UC1, cv::Scalar(0));
    const ExposureStats stats = measureExposure(image, none);
    EXPECT_EQ(stats.pixels, 0);
    EXPECT_DOUBLE_EQ(stats.hct, 0.0);
}

TEST(ExposureMeasure, ColourImagesAreMeasuredOnTheirGreyLevel) {
    const cv::Mat image(8, 8, CV_8UC3, cv::Scalar(200, 200, 200));
    EXPECT_DOUBLE_EQ(measureExposure(image).hct, 200.0);
}

TEST(ExposureMeasure, RejectsNonEightBitImagesAndMismatchedMasks) {
    EXPECT_THROW(measureExposure(cv::Mat(4, 4, CV_16UC1, cv::Scalar(1))), cv::Exception);
    EXPECT_THROW(measureExposure(cv::Mat(4, 4, CV_8UC1), cv::Mat(5, 4, CV_8UC1)), cv::Exception);
}
