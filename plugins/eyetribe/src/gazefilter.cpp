// SPDX-License-Identifier: GPL-3.0-or-later
#include "gazefilter.h"

namespace quadrobot::eyetribe {

std::optional<QPointF> GazeMapper::map(const QPointF &screenPoint) {
    QPointF p = screenPoint;
    if (!m_window.isEmpty()) {
        if (!m_window.contains(p))
            return std::nullopt;
        p -= m_window.topLeft();
    }
    // Exponential smoothing on top of the server's own avg: thesis 5.2.2 saw gaze points
    // "jump significantly" for some users; a little more inertia steadies the cursor at
    // the cost of (smoothing / (1 - smoothing)) frames of lag.
    if (m_last && m_smoothing > 0.0)
        p = *m_last * m_smoothing + p * (1.0 - m_smoothing);
    m_last = p;
    return p;
}

std::optional<qint64> BlinkDetector::process(qint64 timeMs, bool tracked) {
    if (!tracked) {
        // Only a gap after tracked gaze can be a blink: a user arriving in front of the
        // tracker is not blinking.
        if (m_seenTracked && !m_lostSince)
            m_lostSince = timeMs;
        return std::nullopt;
    }
    m_seenTracked = true;
    if (!m_lostSince)
        return std::nullopt;
    const qint64 gap = timeMs - *m_lostSince;
    m_lostSince.reset();
    // Shorter than the window: a dropped frame or two, not a closed eye. Longer: the user
    // looked away or closed the eyes to rest, which must not select (thesis 5.2.2 blames
    // accidental blinks for most eye-tracker errors).
    if (gap >= m_minMs && gap <= m_maxMs)
        return gap;
    return std::nullopt;
}

} // namespace quadrobot::eyetribe
