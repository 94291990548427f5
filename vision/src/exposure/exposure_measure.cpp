// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/exposure_measure.h"

#include <opencv2/imgproc.hpp>

namespace quadrobot::vision {

ExposureStats measureExposure(cv::InputArray image, cv::InputArray mask) {
    const cv::Mat src = image.getMat();
    CV_Assert(!src.empty() && src.depth() == CV_8U && (src.channels() == 1 || src.channels() == 3));
    cv::Mat grey;
    if (src.channels() == 3)
        cv::cvtColor(src, grey, cv::COLOR_BGR2GRAY);
    else
        grey = src;
    const cv::Mat m = mask.getMat();
    CV_Assert(m.empty() || (m.type() == CV_8UC1 && m.size() == grey.size()));

    // A plain 256-bin count instead of cv::calcHist: the loop is as fast and keeps exact
    // integer counts, so H_ct is reproducible bit for bit across OpenCV builds.
    std::array<long long, 256> counts{};
    for (int y = 0; y < grey.rows; ++y) {
        const uchar *row = grey.ptr<uchar>(y);
        const uchar *mrow = m.empty() ? nullptr : m.ptr<uchar>(y);
        for (int x = 0; x < grey.cols; ++x) {
            if (mrow == nullptr || mrow[x] != 0)
                ++counts[row[x]];
        }
    }

    ExposureStats stats;
    long long total = 0;
    double weighted = 0.0;
    for (int i = 0; i < 256; ++i) {
        stats.histogram[static_cast<size_t>(i)] =
            static_cast<double>(counts[static_cast<size_t>(i)]);
        total += counts[static_cast<size_t>(i)];
        weighted += static_cast<double>(i) * static_cast<double>(counts[static_cast<size_t>(i)]);
    }
    stats.pixels = static_cast<int>(total);
    if (total == 0)
        return stats;
    const double n = static_cast<double>(total);
    stats.hct = weighted / n; // thesis eq. 4.6: sum(i * H(i)) / sum(H(i))
    stats.clippedHigh = static_cast<double>(counts[255]) / n;
    stats.clippedLow = static_cast<double>(counts[0]) / n;
    return stats;
}

} // namespace quadrobot::vision
