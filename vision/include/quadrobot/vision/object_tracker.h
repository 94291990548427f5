// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/vision/tabletop_detector.h"

#include <vector>

namespace quadrobot::vision {

/// Gives detected objects stable ids across frames so the patient's current choice does
/// not jump (issue 10). Greedy nearest-centroid matching within a gate, then a second pass
/// that lets an object that moved further keep its id when its shape, size and colour match
/// a track that lost its object. A track missed for a few frames is still reported with
/// its last state (a hand passing over an object must not reorder the list).
class ObjectTracker {
public:
    struct Params {
        /// Largest centroid step between frames for a plain match, m. At 10 fps a hand
        /// slides an object at most ~0.5 m/s -> 5 cm per frame.
        float gateDistance = 0.06F;
        /// Second pass: a lost track and a new object of the same shape within this
        /// distance, m, and sizes within `sizeTolerance`, are the same object moved.
        float reacquireDistance = 0.4F;
        float sizeTolerance = 0.3F; ///< relative, per extent
        /// Frames a track survives unseen (0.3 s at 10 fps).
        int maxMissedFrames = 3;
    };

    explicit ObjectTracker(Params params);
    ObjectTracker();

    /// Assigns ids to \a detections (in place) and returns the current object list:
    /// matched and new objects plus tracks missed for at most maxMissedFrames, by id.
    std::vector<DetectedObject> update(std::vector<DetectedObject> &detections);
    void reset();
    int nextId() const { return m_nextId; }

private:
    struct Track {
        DetectedObject object;
        int missed = 0;
    };
    Params m_params;
    std::vector<Track> m_tracks;
    int m_nextId = 1;
};

} // namespace quadrobot::vision
