// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/vision/cyclops.h"
#include "quadrobot/vision/middlebury.h"

#include <opencv2/core.hpp>

#include <filesystem>
#include <limits>
#include <utility>
#include <vector>

namespace quadrobot::vision {

/// Intrinsics and extrinsics of a stereo pair (OpenCV conventions). Lengths of T are in the
/// unit the calibration board was measured in (metres throughout Quadrobot).
struct StereoCalibration {
    cv::Size imageSize;
    cv::Mat cameraMatrix1; ///< 3x3 CV_64F, left, pixels
    cv::Mat distCoeffs1;   ///< 1xN CV_64F, left
    cv::Mat cameraMatrix2; ///< 3x3 CV_64F, right, pixels
    cv::Mat distCoeffs2;   ///< 1xN CV_64F, right
    cv::Mat R;             ///< 3x3 CV_64F rotation left -> right camera
    cv::Mat T;             ///< 3x1 CV_64F translation left -> right camera, metres
    double rmsError = 0.0; ///< stereo reprojection RMS of the calibration, pixels
};

/// Chessboard pairs found in a capture set and the calibration computed from them.
struct ChessboardCalibrationResult {
    StereoCalibration calibration;
    std::vector<int> usedPairs; ///< indices of the pairs whose board was found in both views
    std::vector<std::vector<cv::Point2f>> leftCorners;  ///< per used pair, sub-pixel corners
    std::vector<std::vector<cv::Point2f>> rightCorners; ///< per used pair
};

/// Stereo calibration from chessboard captures (grey or BGR, all of one size). `pattern` is
/// the inner-corner count (e.g. 9x6), `squareSize` the square side in metres. Pairs where
/// either view misses the board are skipped. Throws std::runtime_error when fewer than 3
/// pairs remain or sizes differ.
ChessboardCalibrationResult calibrateStereoFromChessboards(const std::vector<cv::Mat> &lefts,
                                                           const std::vector<cv::Mat> &rights,
                                                           cv::Size pattern, double squareSize);

/// Reads the OpenCV sample's image list (stereo_calib.xml: left, right, left, right...),
/// names resolved against the list's folder. Throws std::runtime_error naming the file.
std::vector<std::pair<std::filesystem::path, std::filesystem::path>>
readStereoImageList(const std::filesystem::path &file);

/// YAML/XML (cv::FileStorage) with keys image_width, image_height, M1, D1, M2, D2, R, T
/// (the names of OpenCV's stereo_calib sample). Throws std::runtime_error naming the file.
StereoCalibration readStereoCalibration(const std::filesystem::path &file);
void writeStereoCalibration(const std::filesystem::path &file, const StereoCalibration &c);

/// The already rectified pair described by a Middlebury calib.txt: no distortion, R = I,
/// T = (-baseline, 0, 0) in metres, principal points differing by doffs.
StereoCalibration calibrationFromMiddlebury(const MiddleburyCalib &calib);

/// Rectification maps (cv::stereoRectify + initUndistortRectifyMap) and the reprojection
/// matrix Q for one calibration.
class StereoRectifier {
public:
    /// `alpha` as cv::stereoRectify: 0 = only valid pixels, 1 = keep every source pixel.
    explicit StereoRectifier(const StereoCalibration &calibration, double alpha = 0.0);

    /// Remaps a raw pair (of calibration.imageSize) into the rectified views.
    void rectify(const cv::Mat &left, const cv::Mat &right, cv::Mat &leftOut,
                 cv::Mat &rightOut) const;
    /// Rectified pixel coordinates of raw left/right points.
    std::vector<cv::Point2f> rectifyLeftPoints(const std::vector<cv::Point2f> &points) const;
    std::vector<cv::Point2f> rectifyRightPoints(const std::vector<cv::Point2f> &points) const;

    const cv::Mat &Q() const { return m_Q; } ///< 4x4 CV_64F, [X Y Z W] = Q [x y d 1]
    double focalLength() const { return m_P1.at<double>(0, 0); } ///< rectified, pixels
    double baseline() const;                                     ///< metres

private:
    StereoCalibration m_calibration;
    cv::Mat m_R1, m_R2, m_P1, m_P2, m_Q;
    cv::Mat m_map1x, m_map1y, m_map2x, m_map2y;
};

/// Organised XYZRGB cloud in the rectified left camera frame: one point per disparity
/// pixel, NaN coordinates where there is no depth (PCL's organised-cloud convention).
struct PointCloudXYZRGB {
    cv::Mat xyz; ///< CV_32FC3, metres (x right, y down, z forward)
    cv::Mat bgr; ///< CV_8UC3 colour of each point
    int validCount() const;
};

/// Reprojects a CV_32F disparity map (non-finite or <= 0 after Q = no depth) through Q with
/// the colour of `bgr` (same size, CV_8UC3). Points farther than maxDepth metres become NaN.
PointCloudXYZRGB disparityToPointCloud(const cv::Mat &disparity, const cv::Mat &bgr,
                                       const cv::Mat &Q,
                                       float maxDepth = std::numeric_limits<float>::infinity());

/// Parameters of StereoDepthSource.
struct StereoDepthParams {
    CyclopsParams cyclops;     ///< numDisparities is the camera's search range, pixels
    double rectifyAlpha = 0.0; ///< cv::stereoRectify alpha
    float maxDepth = 5.0f;     ///< metres; beyond a tabletop scene's reach the depth is noise
};

/// One RGB-D frame of the stereo camera.
struct StereoRgbdFrame {
    cv::Mat left;      ///< rectified left BGR
    cv::Mat right;     ///< rectified right BGR
    cv::Mat disparity; ///< CV_32F, pixels, kInvalidDisparity = none
    PointCloudXYZRGB cloud;
};

/// Our stereo camera as an RGB-D source: rectify, Cyclops, reproject. Both sensors must run
/// with one shared exposure/gain setting (the exposure controller of the exposure issue
/// meters `meteringImage()` and its single output is applied to both cameras), otherwise
/// the SAD/census costs see a brightness difference that is not in the scene.
class StereoDepthSource {
public:
    StereoDepthSource(const StereoCalibration &calibration, const StereoDepthParams &params);

    StereoRgbdFrame compute(const cv::Mat &leftRaw, const cv::Mat &rightRaw);

    /// The rectified left view of the last frame, for the shared exposure controller.
    const cv::Mat &meteringImage() const { return m_lastLeft; }
    const StereoRectifier &rectifier() const { return m_rectifier; }

private:
    StereoDepthParams m_params;
    StereoRectifier m_rectifier;
    Cyclops m_cyclops;
    cv::Mat m_lastLeft;
};

} // namespace quadrobot::vision
