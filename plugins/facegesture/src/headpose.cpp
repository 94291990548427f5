// SPDX-License-Identifier: GPL-3.0-or-later
#include "headpose.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <cmath>
#include <numbers>

namespace quadrobot::facegesture {

namespace {

/// A generic adult face in eye distances (the eye centres 1 apart), from average adult
/// proportions (outer eye corners 90 mm apart, inner 32 mm, eye centres 62 mm; nose bridge
/// to tip 50 mm, tip 35 mm in front of the inner corners; nostrils 35 mm wide): x to the
/// right of the picture, y down, z away from the camera, so a face looking into the camera
/// has no rotation. Points in the order of HeadPoseEstimator::landmarks().
const std::array<cv::Point3d, HeadPoseEstimator::kPointCount> kModel = {{
    {-0.73, 0.0, 0.18},   // 36 outer corner of the eye on the picture's left
    {-0.26, 0.0, 0.0},    // 39 its inner corner
    {0.26, 0.0, 0.0},     // 42 inner corner of the other eye
    {0.73, 0.0, 0.18},    // 45 its outer corner
    {0.0, -0.05, -0.12},  // 27 top of the nose bridge
    {0.0, 0.2, -0.25},    // 28
    {0.0, 0.42, -0.38},   // 29
    {0.0, 0.62, -0.55},   // 30 nose tip
    {-0.3, 0.75, -0.22},  // 31 nostril wing
    {-0.15, 0.8, -0.32},  // 32
    {0.0, 0.82, -0.38},   // 33 below the tip
    {0.15, 0.8, -0.32},   // 34
    {0.3, 0.75, -0.22},   // 35 nostril wing
}};

double degrees(double radians) {
    return radians * 180.0 / std::numbers::pi;
}

} // namespace

const std::array<int, HeadPoseEstimator::kPointCount> &HeadPoseEstimator::landmarks() {
    static const std::array<int, kPointCount> points = {36, 39, 42, 45, 27, 28, 29,
                                                        30, 31, 32, 33, 34, 35};
    return points;
}

std::optional<HeadPoseAngles> HeadPoseEstimator::estimate(const FaceFrame &frame) {
    if (!frame.found || frame.width <= 0 || frame.height <= 0) {
        m_havePrevious = false;
        return std::nullopt;
    }
    std::vector<cv::Point3d> model(kModel.begin(), kModel.end());
    std::vector<cv::Point2d> image;
    image.reserve(kPointCount);
    for (int i : landmarks()) {
        const ImagePoint &p = frame.landmarks[static_cast<std::size_t>(i)];
        image.emplace_back(p.x, p.y);
    }
    const double f = frame.width;
    const cv::Matx33d camera(f, 0, frame.width / 2.0, 0, f, frame.height / 2.0, 0, 0, 1);
    cv::Mat rvec(3, 1, CV_64F, m_rvec.data());
    cv::Mat tvec(3, 1, CV_64F, m_tvec.data());
    bool ok = false;
    try {
        ok = m_havePrevious
                 ? cv::solvePnP(model, image, camera, cv::noArray(), rvec, tvec, true,
                                cv::SOLVEPNP_ITERATIVE)
                 : cv::solvePnP(model, image, camera, cv::noArray(), rvec, tvec, false,
                                cv::SOLVEPNP_SQPNP);
    } catch (const cv::Exception &) {
        ok = false;
    }
    // solvePnP may have reallocated the output (it does not when the guess is used).
    if (ok && rvec.data != reinterpret_cast<uchar *>(m_rvec.data())) {
        for (int k = 0; k < 3; ++k) {
            m_rvec[static_cast<std::size_t>(k)] = rvec.at<double>(k);
            m_tvec[static_cast<std::size_t>(k)] = tvec.at<double>(k);
        }
    }
    if (!ok || !(m_tvec[2] > 0)) {
        m_havePrevious = false;
        return std::nullopt;
    }
    cv::Matx33d r;
    cv::Rodrigues(cv::Vec3d(m_rvec[0], m_rvec[1], m_rvec[2]), r);
    HeadPoseAngles a;
    // Forward (out of the nose) is -z in the model.
    const double fx = -r(0, 2), fy = -r(1, 2), fz = -r(2, 2);
    if (!(fz < 0)) { // facing away from the camera: not a usable fit
        m_havePrevious = false;
        return std::nullopt;
    }
    m_havePrevious = true;
    a.facingX = fx;
    a.facingY = fy;
    a.yawDeg = degrees(std::atan2(fx, -fz));
    a.pitchDeg = degrees(std::atan2(fy, -fz));
    a.rollDeg = degrees(std::atan2(r(1, 0), r(0, 0)));
    std::vector<cv::Point2d> projected;
    cv::projectPoints(model, cv::Vec3d(m_rvec[0], m_rvec[1], m_rvec[2]),
                      cv::Vec3d(m_tvec[0], m_tvec[1], m_tvec[2]), camera, cv::noArray(),
                      projected);
    double sum = 0;
    for (std::size_t i = 0; i < projected.size(); ++i) {
        const cv::Point2d d = projected[i] - image[i];
        sum += d.dot(d);
    }
    a.reprojectionPx = std::sqrt(sum / static_cast<double>(projected.size()));
    return a;
}

} // namespace quadrobot::facegesture
