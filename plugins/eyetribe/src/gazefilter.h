// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "trackerprotocol.h"

#include <QPointF>
#include <QRectF>

#include <optional>

namespace quadrobot::eyetribe {

/// Tracker screen pixels -> window pixels, with optional exponential smoothing.
class GazeMapper {
public:
    /// \a smoothing in [0, 1): weight of the previous point (0 = the server's avg as is).
    explicit GazeMapper(double smoothing = 0.0)
        : m_smoothing(smoothing) {}

    /// The window the screens are drawn in, in screen pixels. Empty: no mapping (window
    /// coordinates = screen coordinates).
    void setWindow(const QRectF &window) { m_window = window; }
    QRectF window() const { return m_window; }

    /// Maps one tracked frame's gaze point. Returns nullopt when the point falls outside
    /// the window: looking away from the app must not move its cursor.
    std::optional<QPointF> map(const QPointF &screenPoint);
    /// Tracking was lost: the next point starts a new smoothing run.
    void reset() { m_last.reset(); }

private:
    double m_smoothing;
    QRectF m_window;
    std::optional<QPointF> m_last;
};

/// Time-based blink detection (thesis 3.5.3): gaze lost for a while and back = a blink.
/// Durations are measured from the first untracked frame to the next tracked one, on the
/// tracker's own frame clock (ms).
class BlinkDetector {
public:
    BlinkDetector(int minMs, int maxMs)
        : m_minMs(minMs)
        , m_maxMs(maxMs) {}

    /// Feeds one frame; returns the blink duration (ms) when this frame ends a blink.
    std::optional<qint64> process(qint64 timeMs, bool tracked);
    /// Length of the current gap (ms) at \a timeMs, 0 while tracked.
    qint64 gapMs(qint64 timeMs) const { return m_lostSince ? timeMs - *m_lostSince : 0; }

private:
    int m_minMs;
    int m_maxMs;
    bool m_seenTracked = false;
    std::optional<qint64> m_lostSince;
};

} // namespace quadrobot::eyetribe
