// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "faceframe.h"

#include <cstddef>
#include <deque>
#include <vector>

namespace quadrobot::facegesture {

/// Geometric measures of one frame's landmarks, scale-free (in eye distances) so that they do
/// not change when the person leans towards or away from the camera. Image sides.
struct FaceMeasures {
    bool valid = false;
    double eyeDistance = 0; ///< px between the two eye centres
    /// Eye aspect ratio (Soukupová & Čech 2016): lid opening over eye width; about 0.3 open,
    /// below 0.2 closed.
    double earImageLeft = 0;
    double earImageRight = 0;
    double bandImageLeft = 0; ///< FaceFrame::eyeBandImageLeft
    double bandImageRight = 0;
    double mouthGap = 0;   ///< inner-lip opening (62-66) / eye distance; ~0 closed
    double browHeight = 0; ///< mean height of the ten brow points above the eye line / eye distance
    /// Head turn: + when the nose points to the right of the picture, degrees. From the nose
    /// tip's offset from the eyes' midpoint along the eye line (the gestures use this; the
    /// pose* fields below are cv::solvePnP's, for the pointer's pose source).
    double yawDeg = 0;
    /// Head nod: + when the nose points down (relative, not zero at a frontal face: the
    /// neutral value depends on the nose; GestureEngine subtracts the person's own).
    double pitchDeg = 0;
    double rollDeg = 0; ///< + clockwise in the picture
    /// Head-pointer source: mean of the nose points 27-35 in image pixels (the nose moves
    /// with both turning and leaning; averaging nine points halves the landmark noise).
    double noseX = 0;
    double noseY = 0;
    /// Head pose from cv::solvePnP (HeadPoseEstimator; GestureEngine fills these when the
    /// pointer's source is the pose, measureFace cannot: the fit starts from the previous
    /// frame's pose). poseValid false: no fit, or not asked for.
    bool poseValid = false;
    double facingX = 0; ///< HeadPoseAngles::facingX: + nose towards the picture's right
    double facingY = 0; ///< + nose down
    double poseRollDeg = 0;
    double posePitchDeg = 0;
    double poseYawDeg = 0;
};

/// The measures of \a frame (valid only when frame.found).
FaceMeasures measureFace(const FaceFrame &frame);

/// The nose tip sits about 0.8 eye distances in front of the eyes' turning axis (fitted on the
/// labelled turns: 0.3 eye distances of offset in st_KatieHill's ~22° turn, 0.22 in
/// clm_cap12_edit's ~15°), so yaw = asin(offset / 0.8).
inline constexpr double kNoseDepth = 0.8;

/// A running percentile of the last N values (robust baselines: a person's open-eye level, the
/// resting mouth, the neutral head). N is small (a few hundred), so each query sorts a copy.
class RunningPercentile {
public:
    RunningPercentile(std::size_t window, double quantile);
    void add(double value);
    /// The quantile of the values in the window; 0 when empty.
    double value() const;
    std::size_t count() const { return m_values.size(); }
    void clear();

private:
    std::size_t m_window;
    double m_quantile;
    std::deque<double> m_values;
    mutable std::vector<double> m_scratch;
    mutable bool m_dirty = true;
    mutable double m_cached = 0;
};

} // namespace quadrobot::facegesture
