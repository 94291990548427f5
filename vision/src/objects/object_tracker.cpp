// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/object_tracker.h"

#include <algorithm>
#include <tuple>

namespace quadrobot::vision {

ObjectTracker::ObjectTracker(Params params) : m_params(params) {}
ObjectTracker::ObjectTracker() : ObjectTracker(Params{}) {}

void ObjectTracker::reset() {
    m_tracks.clear();
    m_nextId = 1;
}

namespace {
bool sizesAgree(const DetectedObject &a, const DetectedObject &b, float tolerance) {
    if (a.shape != b.shape)
        return false;
    // Box footprints may come back with width and depth swapped (minAreaRect), so compare
    // the sorted footprint extents and the height separately.
    float fa[2] = {a.size.x(), a.size.y()};
    float fb[2] = {b.size.x(), b.size.y()};
    std::sort(fa, fa + 2);
    std::sort(fb, fb + 2);
    auto close = [&](float x, float y) {
        return std::abs(x - y) <= tolerance * std::max({x, y, 0.01F});
    };
    return close(fa[0], fb[0]) && close(fa[1], fb[1]) && close(a.size.z(), b.size.z());
}
} // namespace

std::vector<DetectedObject> ObjectTracker::update(std::vector<DetectedObject> &detections) {
    std::vector<bool> trackUsed(m_tracks.size(), false);
    std::vector<bool> detUsed(detections.size(), false);

    // Pass 1: all (track, detection) pairs within the gate, closest first (greedy assignment
    // is optimal enough when objects are farther apart than the gate, as clustering demands).
    auto matchPass = [&](float gate, bool needSameLook) {
        std::vector<std::tuple<float, std::size_t, std::size_t>> pairs;
        for (std::size_t t = 0; t < m_tracks.size(); ++t) {
            if (trackUsed[t])
                continue;
            for (std::size_t d = 0; d < detections.size(); ++d) {
                if (detUsed[d])
                    continue;
                const float dist =
                    (m_tracks[t].object.position - detections[d].position).norm();
                if (dist > gate)
                    continue;
                if (needSameLook &&
                    !sizesAgree(m_tracks[t].object, detections[d], m_params.sizeTolerance))
                    continue;
                pairs.emplace_back(dist, t, d);
            }
        }
        std::sort(pairs.begin(), pairs.end());
        for (const auto &[dist, t, d] : pairs) {
            if (trackUsed[t] || detUsed[d])
                continue;
            trackUsed[t] = true;
            detUsed[d] = true;
            detections[d].id = m_tracks[t].object.id;
            m_tracks[t].object = detections[d];
            m_tracks[t].missed = 0;
        }
    };
    matchPass(m_params.gateDistance, false);
    // Pass 2: an object slid further than the gate in one frame keeps its id if it looks
    // the same (shape and size) as a track that just lost its object.
    matchPass(m_params.reacquireDistance, true);

    for (std::size_t t = 0; t < m_tracks.size(); ++t)
        if (!trackUsed[t])
            ++m_tracks[t].missed;
    m_tracks.erase(std::remove_if(m_tracks.begin(), m_tracks.end(),
                                  [&](const Track &tr) {
                                      return tr.missed > m_params.maxMissedFrames;
                                  }),
                   m_tracks.end());
    for (std::size_t d = 0; d < detections.size(); ++d) {
        if (detUsed[d])
            continue;
        detections[d].id = m_nextId++;
        m_tracks.push_back({detections[d], 0});
    }

    std::vector<DetectedObject> current;
    current.reserve(m_tracks.size());
    for (const auto &tr : m_tracks)
        current.push_back(tr.object);
    std::sort(current.begin(), current.end(),
              [](const DetectedObject &a, const DetectedObject &b) { return a.id < b.id; });
    return current;
}

} // namespace quadrobot::vision
