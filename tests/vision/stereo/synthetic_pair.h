// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>

namespace quadrobot::vision::test {

/// A rectified synthetic pair with exactly known integer disparities: a background plane at
/// `background` px and a textured rectangle `box` (left-view coordinates) at `foreground`
/// px. The textures are blobby (blurred noise, quantised to 8 levels) so that MSERs exist;
/// the box uses grey levels 136..248 and the background 8..120 unless `sharedLevels`, so
/// that by default no extremal region straddles the depth edge.
struct SyntheticPair {
    cv::Mat left;      ///< CV_8UC3
    cv::Mat right;     ///< CV_8UC3
    cv::Mat disparity; ///< CV_32F ground truth, +inf where occluded in the right view
};

/// Blurred noise quantised to 8 flat grey levels base, base + 16, ..., base + 112.
inline cv::Mat blobTexture(cv::Size size, unsigned seed, double blur, int base) {
    cv::RNG rng(seed);
    cv::Mat noise(size, CV_32F);
    rng.fill(noise, cv::RNG::UNIFORM, 0.0, 1.0);
    cv::GaussianBlur(noise, noise, cv::Size(), blur);
    cv::normalize(noise, noise, 0.0, 1.0, cv::NORM_MINMAX);
    cv::Mat grey;
    noise.convertTo(grey, CV_8U, 7.0);
    grey.convertTo(grey, CV_8U, 16.0, base); // flat levels: crisp extremal regions
    cv::Mat bgr;
    cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
    return bgr;
}

inline SyntheticPair makeSyntheticPair(cv::Size size, int background, int foreground, cv::Rect box,
                                       bool sharedLevels = false) {
    const int margin = foreground + 1;
    const cv::Mat far = blobTexture(cv::Size(size.width + margin, size.height), 7, 4.0, 8);
    const cv::Mat near =
        blobTexture(box.size() + cv::Size(margin, 0), 11, 3.0, sharedLevels ? 8 : 136);
    SyntheticPair pair;
    pair.left.create(size, CV_8UC3);
    pair.right.create(size, CV_8UC3);
    pair.disparity.create(size, CV_32F);
    // Scene point at texture column u shows up at x = u - margin + d in the left view and at
    // x - d in the right view.
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            const bool inBox = box.contains(cv::Point(x, y));
            pair.left.at<cv::Vec3b>(y, x) = inBox
                                                ? near.at<cv::Vec3b>(y - box.y, x - box.x + margin)
                                                : far.at<cv::Vec3b>(y, x + margin - background);
            pair.disparity.at<float>(y, x) = static_cast<float>(inBox ? foreground : background);
            const int xl = x + foreground; // right pixel x sees the box if xl is in it
            const bool seesBox = box.contains(cv::Point(xl, y));
            pair.right.at<cv::Vec3b>(y, x) =
                seesBox ? near.at<cv::Vec3b>(y - box.y, xl - box.x + margin)
                        : far.at<cv::Vec3b>(y, x + margin);
        }
    // Background just left of the box is hidden behind it in the right view: left x maps
    // to right x - background, which the box covers for x in [box.x - (fg - bg), box.x).
    for (int y = box.y; y < box.y + box.height; ++y)
        for (int x = std::max(0, box.x - (foreground - background)); x < box.x; ++x)
            pair.disparity.at<float>(y, x) = std::numeric_limits<float>::infinity();
    return pair;
}

} // namespace quadrobot::vision::test
