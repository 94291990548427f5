// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "faceframe.h"

#include <array>
#include <optional>

namespace quadrobot::facegesture {

/// Which way the head faces, from cv::solvePnP on the rigid landmarks (issue 20: "head pose
/// from cv::solvePnP on the landmarks").
struct HeadPoseAngles {
    /// The face's forward direction (out of the nose) in the camera's axes, a unit vector's x
    /// and y: + when the nose points to the right of / down the picture; (0, 0) looking
    /// straight into the camera. The pointer uses these (sin of the turn, about).
    double facingX = 0;
    double facingY = 0;
    double yawDeg = 0;   ///< + nose towards the right of the picture
    double pitchDeg = 0; ///< + nose down
    double rollDeg = 0;  ///< + clockwise in the picture
    double reprojectionPx = 0; ///< RMS landmark distance from the fitted model (image px)
};

/// Head pose from the 68 landmarks: a generic 3-D face (eye corners, nose bridge, nose tip
/// and nostrils — the points that do not move with the mouth, the brows or the jaw) fitted
/// with cv::solvePnP (SOLVEPNP_SQPNP for a new face, then SOLVEPNP_ITERATIVE from the previous
/// frame's pose), camera matrix from the picture's size (focal length = width, a webcam's
/// ~55° field of view; no distortion). Only the change of pose from the person's own neutral
/// matters to the pointer, so the generic model's errors mostly cancel.
class HeadPoseEstimator {
public:
    /// The pose of \a frame's face; nullopt when there is no face or the fit failed.
    std::optional<HeadPoseAngles> estimate(const FaceFrame &frame);
    /// The next estimate starts afresh (a new face).
    void reset() { m_havePrevious = false; }

    /// The model's points, in eye distances (x right, y down, z away from the camera, the
    /// inner eye corners at z = 0), and the landmarks they stand for.
    static constexpr int kPointCount = 13;
    static const std::array<int, kPointCount> &landmarks();

private:
    bool m_havePrevious = false;
    std::array<double, 3> m_rvec{};
    std::array<double, 3> m_tvec{};
};

} // namespace quadrobot::facegesture
