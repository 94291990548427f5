// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The random-dot calibration boards of Yang, Normand & Moreau (ISMAR 2016), the pattern the
// thesis uses (4.1.1): random dark dots printed on the board, random bright dots projected
// onto it. Dots carry no identity, so each detected set is matched to its known coordinates
// by local geometric consistency (LGC, after Yang et al.): a point and two of its nearest
// neighbours form a local affine frame, the other neighbours' coordinates in that frame are
// (nearly) invariant to the board's pose, and frames that agree seed a homography that must
// explain the rest of the dots.
// Units: pattern units as in the files (Yang's: 0.1 mm), board millimetres, pixels.

#include "quadrobot/vision/procam_calibration.h"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace quadrobot::vision {

/// A dot-coordinate file of Yang et al.: line 1 "x0 y0 x1 y1" (extent), line 2 the count,
/// then "x y" per dot, in pattern units.
struct RandomDotPattern {
    cv::Rect2d extent;               ///< pattern units
    std::vector<cv::Point2f> points; ///< dot centres, pattern units
};

/// Reads a Yang et al. coordinate file. Errors name file:line:column.
bool loadRandomDotPattern(const std::string &path, RandomDotPattern *pattern, std::string *error);

/// What one random-dot calibration uses: the printed board and the projected dots.
struct RandomDotParams {
    RandomDotPattern printed;   ///< board dots (e.g. B4Pattern.txt)
    RandomDotPattern projected; ///< projected dots (e.g. B4PatternProjected.txt)
    /// Millimetres per pattern unit of the printed board: Yang's B4 file spans 3530 x 2500
    /// units for a 353 x 250 mm sheet, so 0.1.
    double unitMm = 0.1;
    /// Dot radius in pattern units (Yang's B4 images: 20, i.e. 2 mm printed).
    double dotRadiusUnits = 20;
    cv::Size projector{1024, 768};
    /// Projector pixels per pattern unit of the projected dots. 0: the pattern's extent fills
    /// 60 % of the projector image's width or height (whichever binds).
    double projectedScalePx = 0;
    /// Projector pixel of the projected extent's top-left corner. (-1, -1): centred.
    cv::Point2d projectedOrigin{-1, -1};
};

/// Board coordinates (mm, z = 0) of the printed dots.
std::vector<cv::Point3f> randomDotBoardPoints(const RandomDotParams &params);
/// Projector pixels of the projected dots (same order as params.projected.points).
std::vector<cv::Point2f> randomDotProjectorPixels(const RandomDotParams &params);
/// The projector image: white dots on black (thesis fig. 4.4), CV_8UC1 of params.projector.
cv::Mat randomDotProjectorImage(const RandomDotParams &params);

/// LGC matching of \a detected points (pixels) to \a model points (any plane units) related
/// by a plane projective map (plus mild lens distortion). Returns, per detected point, the
/// index of its model point or -1. Empty when no consistent match explains at least 12 dots
/// and a third of the smaller set. \a rmsPx: residual of the final homography, px.
std::vector<int> matchRandomDots(const std::vector<cv::Point2f> &detected,
                                 const std::vector<cv::Point2f> &model, double *rmsPx = nullptr);

/// Dots found in one camera frame and their identities (index into the pattern's points).
struct RandomDotDetection {
    std::vector<cv::Point2f> printed;   ///< dark dots, px
    std::vector<int> printedIds;        ///< index in params.printed.points
    std::vector<cv::Point2f> projected; ///< bright dots on the board, px
    std::vector<int> projectedIds;      ///< index in params.projected.points
    bool complete() const { return !printed.empty() && !projected.empty(); }
};
/// Finds dark and bright blobs, keeps the bright ones inside the printed dots' hull (on the
/// board) and matches both sets; unmatched dots are dropped, a set that does not match is
/// left empty.
RandomDotDetection detectRandomDots(const cv::Mat &gray, const RandomDotParams &params);

/// The random-dot method on still frames (params[i] says where frames[i]'s dots were
/// projected): Zhang on the printed dots, the board-camera homography from the undistorted
/// printed dots maps the projected dots onto the board, then calibrateViews() (with the
/// projector refined from all its points in the camera frame, as the dots method).
bool calibrateRandomDots(const std::vector<cv::Mat> &frames,
                         const std::vector<RandomDotParams> &params, ProcamCalibration *out,
                         std::string *error, std::vector<int> *usedFrames = nullptr);

} // namespace quadrobot::vision
