// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/stereo_camera.h"

#include "quadrobot/vision/stereo_metrics.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>

namespace fs = std::filesystem;

namespace quadrobot::vision {
namespace {

[[noreturn]] void fail(const fs::path &file, const std::string &what) {
    throw std::runtime_error(file.string() + ": " + what);
}

// Tolerance for "already rectified": a Middlebury pair has exactly R = I and T on the x axis.
constexpr double kRectifiedTolerance = 1e-9;

bool isAlreadyRectified(const StereoCalibration &c) {
    const bool noDistortion = (c.distCoeffs1.empty() || cv::norm(c.distCoeffs1) == 0.0) &&
                              (c.distCoeffs2.empty() || cv::norm(c.distCoeffs2) == 0.0);
    return noDistortion && cv::norm(c.R, cv::Mat::eye(3, 3, CV_64F)) < kRectifiedTolerance &&
           std::abs(c.T.at<double>(1)) < kRectifiedTolerance &&
           std::abs(c.T.at<double>(2)) < kRectifiedTolerance &&
           std::abs(c.cameraMatrix1.at<double>(1, 1) - c.cameraMatrix2.at<double>(1, 1)) <
               kRectifiedTolerance &&
           std::abs(c.cameraMatrix1.at<double>(1, 2) - c.cameraMatrix2.at<double>(1, 2)) <
               kRectifiedTolerance;
}

std::vector<cv::Point3f> boardPoints(cv::Size pattern, double squareSize) {
    std::vector<cv::Point3f> points;
    for (int y = 0; y < pattern.height; ++y)
        for (int x = 0; x < pattern.width; ++x)
            points.emplace_back(static_cast<float>(x * squareSize),
                                static_cast<float>(y * squareSize), 0.0f);
    return points;
}

bool findCorners(const cv::Mat &image, cv::Size pattern, std::vector<cv::Point2f> &corners) {
    cv::Mat grey = image;
    if (image.channels() == 3)
        cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    if (!cv::findChessboardCorners(grey, pattern, corners,
                                   cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
        return false;
    // 11x11 search window, as OpenCV's stereo_calib sample on these 640x480 captures.
    cv::cornerSubPix(grey, corners, cv::Size(11, 11), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01));
    return true;
}

} // namespace

ChessboardCalibrationResult calibrateStereoFromChessboards(const std::vector<cv::Mat> &lefts,
                                                           const std::vector<cv::Mat> &rights,
                                                           cv::Size pattern, double squareSize) {
    if (lefts.size() != rights.size() || lefts.empty())
        throw std::runtime_error("calibrateStereoFromChessboards: need as many left as right "
                                 "images, at least one");
    ChessboardCalibrationResult result;
    const cv::Size size = lefts.front().size();
    std::vector<std::vector<cv::Point3f>> objects;
    for (std::size_t i = 0; i < lefts.size(); ++i) {
        if (lefts[i].size() != size || rights[i].size() != size)
            throw std::runtime_error("calibrateStereoFromChessboards: pair " + std::to_string(i) +
                                     " differs in size from the first image");
        std::vector<cv::Point2f> l, r;
        if (!findCorners(lefts[i], pattern, l) || !findCorners(rights[i], pattern, r))
            continue;
        result.usedPairs.push_back(static_cast<int>(i));
        result.leftCorners.push_back(l);
        result.rightCorners.push_back(r);
        objects.push_back(boardPoints(pattern, squareSize));
    }
    // Below 3 views the intrinsics are underdetermined (Zhang's method).
    if (result.usedPairs.size() < 3)
        throw std::runtime_error("calibrateStereoFromChessboards: board found in only " +
                                 std::to_string(result.usedPairs.size()) + " pairs, need 3");
    StereoCalibration &c = result.calibration;
    c.imageSize = size;
    c.cameraMatrix1 = cv::initCameraMatrix2D(objects, result.leftCorners, size, 0);
    c.cameraMatrix2 = cv::initCameraMatrix2D(objects, result.rightCorners, size, 0);
    cv::Mat E, F;
    // The flags of OpenCV's stereo_calib sample: shared focal length ratio, zero tangential
    // distortion and a rational model; all that 13 pairs of one board constrain well.
    c.rmsError = cv::stereoCalibrate(
        objects, result.leftCorners, result.rightCorners, c.cameraMatrix1, c.distCoeffs1,
        c.cameraMatrix2, c.distCoeffs2, size, c.R, c.T, E, F,
        cv::CALIB_FIX_ASPECT_RATIO | cv::CALIB_ZERO_TANGENT_DIST | cv::CALIB_USE_INTRINSIC_GUESS |
            cv::CALIB_SAME_FOCAL_LENGTH | cv::CALIB_RATIONAL_MODEL | cv::CALIB_FIX_K3 |
            cv::CALIB_FIX_K4 | cv::CALIB_FIX_K5,
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-5));
    return result;
}

std::vector<std::pair<fs::path, fs::path>> readStereoImageList(const fs::path &file) {
    cv::FileStorage fsIn;
    try {
        fsIn.open(file.string(), cv::FileStorage::READ);
    } catch (const cv::Exception &e) {
        fail(file, std::string("cannot parse image list: ") + e.what());
    }
    if (!fsIn.isOpened())
        fail(file, "cannot open image list");
    const cv::FileNode node = fsIn.getFirstTopLevelNode();
    if (node.type() != cv::FileNode::SEQ)
        fail(file, "expected a sequence of image names");
    std::vector<std::string> names;
    for (const auto &item : node)
        names.push_back(static_cast<std::string>(item));
    if (names.size() % 2 != 0)
        fail(file, "odd number of image names (expected left, right pairs)");
    std::vector<std::pair<fs::path, fs::path>> pairs;
    for (std::size_t i = 0; i < names.size(); i += 2)
        pairs.emplace_back(file.parent_path() / names[i], file.parent_path() / names[i + 1]);
    return pairs;
}

StereoCalibration readStereoCalibration(const fs::path &file) {
    cv::FileStorage in;
    try {
        in.open(file.string(), cv::FileStorage::READ);
    } catch (const cv::Exception &e) {
        fail(file, std::string("cannot parse calibration: ") + e.what());
    }
    if (!in.isOpened())
        fail(file, "cannot open calibration");
    StereoCalibration c;
    in["image_width"] >> c.imageSize.width;
    in["image_height"] >> c.imageSize.height;
    in["M1"] >> c.cameraMatrix1;
    in["D1"] >> c.distCoeffs1;
    in["M2"] >> c.cameraMatrix2;
    in["D2"] >> c.distCoeffs2;
    in["R"] >> c.R;
    in["T"] >> c.T;
    in["rms"] >> c.rmsError;
    const char *missing = c.imageSize.area() <= 0                    ? "image_width/image_height"
                          : c.cameraMatrix1.size() != cv::Size(3, 3) ? "M1"
                          : c.cameraMatrix2.size() != cv::Size(3, 3) ? "M2"
                          : c.R.size() != cv::Size(3, 3)             ? "R"
                          : c.T.total() != 3                         ? "T"
                                                                     : nullptr;
    if (missing)
        fail(file, std::string("missing or malformed '") + missing + "'");
    for (cv::Mat *m :
         {&c.cameraMatrix1, &c.distCoeffs1, &c.cameraMatrix2, &c.distCoeffs2, &c.R, &c.T})
        if (!m->empty())
            m->convertTo(*m, CV_64F);
    c.T = c.T.reshape(1, 3);
    return c;
}

void writeStereoCalibration(const fs::path &file, const StereoCalibration &c) {
    cv::FileStorage out(file.string(), cv::FileStorage::WRITE);
    if (!out.isOpened())
        fail(file, "cannot write calibration");
    out << "image_width" << c.imageSize.width << "image_height" << c.imageSize.height << "M1"
        << c.cameraMatrix1 << "D1" << c.distCoeffs1 << "M2" << c.cameraMatrix2 << "D2"
        << c.distCoeffs2 << "R" << c.R << "T" << c.T << "rms" << c.rmsError;
}

StereoCalibration calibrationFromMiddlebury(const MiddleburyCalib &m) {
    StereoCalibration c;
    c.imageSize = cv::Size(m.width, m.height);
    c.cameraMatrix1 = cv::Mat(m.cam0).clone();
    c.cameraMatrix2 = cv::Mat(m.cam1).clone();
    c.distCoeffs1 = cv::Mat::zeros(1, 5, CV_64F);
    c.distCoeffs2 = cv::Mat::zeros(1, 5, CV_64F);
    c.R = cv::Mat::eye(3, 3, CV_64F);
    // calib.txt gives the baseline in millimetres; the right camera sits at +x.
    c.T = (cv::Mat_<double>(3, 1) << -m.baseline / 1000.0, 0.0, 0.0);
    return c;
}

StereoRectifier::StereoRectifier(const StereoCalibration &c, double alpha)
    : m_calibration(c) {
    if (c.cameraMatrix1.empty() || c.cameraMatrix2.empty() || c.R.empty() || c.T.empty())
        throw std::invalid_argument("StereoRectifier: incomplete calibration");
    if (isAlreadyRectified(c)) {
        // Keep both principal points (Middlebury's doffs = cx1 - cx0): Q then gives
        // Z = f * B / (d + doffs) exactly as calib.txt documents.
        const double f = c.cameraMatrix1.at<double>(0, 0);
        const double cx0 = c.cameraMatrix1.at<double>(0, 2);
        const double cx1 = c.cameraMatrix2.at<double>(0, 2);
        const double cy = c.cameraMatrix1.at<double>(1, 2);
        const double tx = c.T.at<double>(0);
        m_R1 = cv::Mat::eye(3, 3, CV_64F);
        m_R2 = cv::Mat::eye(3, 3, CV_64F);
        m_P1 = (cv::Mat_<double>(3, 4) << f, 0, cx0, 0, 0, f, cy, 0, 0, 0, 1, 0);
        m_P2 = (cv::Mat_<double>(3, 4) << f, 0, cx1, f * tx, 0, f, cy, 0, 0, 0, 1, 0);
        m_Q = (cv::Mat_<double>(4, 4) << 1, 0, 0, -cx0, 0, 1, 0, -cy, 0, 0, 0, f, 0, 0, -1.0 / tx,
               (cx0 - cx1) / tx);
        return;
    }
    cv::stereoRectify(c.cameraMatrix1, c.distCoeffs1, c.cameraMatrix2, c.distCoeffs2, c.imageSize,
                      c.R, c.T, m_R1, m_R2, m_P1, m_P2, m_Q, cv::CALIB_ZERO_DISPARITY, alpha,
                      c.imageSize);
    cv::initUndistortRectifyMap(c.cameraMatrix1, c.distCoeffs1, m_R1, m_P1, c.imageSize, CV_32FC1,
                                m_map1x, m_map1y);
    cv::initUndistortRectifyMap(c.cameraMatrix2, c.distCoeffs2, m_R2, m_P2, c.imageSize, CV_32FC1,
                                m_map2x, m_map2y);
}

double StereoRectifier::baseline() const {
    return -m_P2.at<double>(0, 3) / focalLength();
}

void StereoRectifier::rectify(const cv::Mat &left, const cv::Mat &right, cv::Mat &leftOut,
                              cv::Mat &rightOut) const {
    if (left.size() != m_calibration.imageSize || right.size() != m_calibration.imageSize)
        throw std::invalid_argument("StereoRectifier::rectify: images differ from the "
                                    "calibrated size");
    if (m_map1x.empty()) {
        left.copyTo(leftOut);
        right.copyTo(rightOut);
        return;
    }
    cv::remap(left, leftOut, m_map1x, m_map1y, cv::INTER_LINEAR);
    cv::remap(right, rightOut, m_map2x, m_map2y, cv::INTER_LINEAR);
}

std::vector<cv::Point2f>
StereoRectifier::rectifyLeftPoints(const std::vector<cv::Point2f> &points) const {
    std::vector<cv::Point2f> out;
    cv::undistortPoints(points, out, m_calibration.cameraMatrix1, m_calibration.distCoeffs1, m_R1,
                        m_P1);
    return out;
}

std::vector<cv::Point2f>
StereoRectifier::rectifyRightPoints(const std::vector<cv::Point2f> &points) const {
    std::vector<cv::Point2f> out;
    cv::undistortPoints(points, out, m_calibration.cameraMatrix2, m_calibration.distCoeffs2, m_R2,
                        m_P2);
    return out;
}

int PointCloudXYZRGB::validCount() const {
    int n = 0;
    for (int y = 0; y < xyz.rows; ++y)
        for (int x = 0; x < xyz.cols; ++x)
            if (std::isfinite(xyz.at<cv::Vec3f>(y, x)[2]))
                ++n;
    return n;
}

PointCloudXYZRGB disparityToPointCloud(const cv::Mat &disparity, const cv::Mat &bgr,
                                       const cv::Mat &Q, float maxDepth) {
    if (disparity.type() != CV_32FC1 || bgr.type() != CV_8UC3 || bgr.size() != disparity.size())
        throw std::invalid_argument("disparityToPointCloud: need CV_32F disparity and a CV_8UC3 "
                                    "image of the same size");
    if (Q.size() != cv::Size(4, 4))
        throw std::invalid_argument("disparityToPointCloud: Q must be 4x4");
    cv::Matx44d q;
    Q.convertTo(cv::Mat(4, 4, CV_64F, q.val), CV_64F);
    PointCloudXYZRGB cloud;
    cloud.xyz.create(disparity.size(), CV_32FC3);
    cloud.bgr = bgr.clone();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int y = 0; y < disparity.rows; ++y) {
        const float *d = disparity.ptr<float>(y);
        cv::Vec3f *out = cloud.xyz.ptr<cv::Vec3f>(y);
        for (int x = 0; x < disparity.cols; ++x) {
            out[x] = cv::Vec3f(nan, nan, nan);
            if (!std::isfinite(d[x]))
                continue;
            const cv::Vec4d h = q * cv::Vec4d(x, y, d[x], 1.0);
            if (h[3] <= 0.0) // at or behind infinity: d <= -doffs
                continue;
            const cv::Vec3f p(static_cast<float>(h[0] / h[3]), static_cast<float>(h[1] / h[3]),
                              static_cast<float>(h[2] / h[3]));
            if (p[2] > 0.0f && p[2] <= maxDepth)
                out[x] = p;
        }
    }
    return cloud;
}

StereoDepthSource::StereoDepthSource(const StereoCalibration &calibration,
                                     const StereoDepthParams &params)
    : m_params(params)
    , m_rectifier(calibration, params.rectifyAlpha)
    , m_cyclops(params.cyclops) {}

StereoRgbdFrame StereoDepthSource::compute(const cv::Mat &leftRaw, const cv::Mat &rightRaw) {
    StereoRgbdFrame frame;
    m_rectifier.rectify(leftRaw, rightRaw, frame.left, frame.right);
    cv::Mat left = frame.left;
    cv::Mat right = frame.right;
    if (left.channels() == 1) {
        cv::cvtColor(frame.left, left, cv::COLOR_GRAY2BGR);
        cv::cvtColor(frame.right, right, cv::COLOR_GRAY2BGR);
    }
    frame.disparity = m_cyclops.compute(left, right);
    frame.cloud = disparityToPointCloud(frame.disparity, left, m_rectifier.Q(), m_params.maxDepth);
    m_lastLeft = frame.left;
    return frame;
}

} // namespace quadrobot::vision
