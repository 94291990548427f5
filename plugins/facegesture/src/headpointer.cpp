// SPDX-License-Identifier: GPL-3.0-or-later
#include "headpointer.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace quadrobot::facegesture {

namespace {
/// Smoothing factor of a first-order low-pass with cut-off \a hz over \a dtSeconds.
double alpha(double hz, double dtSeconds) {
    const double tau = 1.0 / (2 * std::numbers::pi * hz);
    return 1.0 / (1.0 + tau / dtSeconds);
}
} // namespace

OneEuroFilter::OneEuroFilter(double minCutoffHz, double beta, double derivativeCutoffHz,
                             double speedFloor)
    : m_minCutoff(std::max(1e-3, minCutoffHz))
    , m_beta(std::max(0.0, beta))
    , m_dCutoff(std::max(1e-3, derivativeCutoffHz))
    , m_speedFloor(std::max(0.0, speedFloor)) {}

double OneEuroFilter::filter(double value, std::int64_t timeMs) {
    if (!m_started) {
        m_started = true;
        m_value = value;
        m_derivative = 0;
        m_time = timeMs;
        return value;
    }
    // Frames with the same time stamp (duplicated frames in a file) count as 1 ms apart.
    const double dt = std::max<std::int64_t>(1, timeMs - m_time) / 1000.0;
    m_time = timeMs;
    const double rawDerivative = (value - m_value) / dt;
    m_derivative += alpha(m_dCutoff, dt) * (rawDerivative - m_derivative);
    const double cutoff =
        m_minCutoff + m_beta * std::max(0.0, std::abs(m_derivative) - m_speedFloor);
    m_value += alpha(cutoff, dt) * (value - m_value);
    return m_value;
}

HeadPointer::HeadPointer(Params params)
    : m_params(params)
    , m_fx(params.minCutoffHz, params.beta, 1.0, params.speedFloorPx)
    , m_fy(params.minCutoffHz, params.beta, 1.0, params.speedFloorPx) {}

void HeadPointer::setParams(const Params &params) {
    if (params.source != m_params.source)
        recentre(); // the neutral is in the old source's units
    m_params = params;
    m_fx = OneEuroFilter(params.minCutoffHz, params.beta, 1.0, params.speedFloorPx);
    m_fy = OneEuroFilter(params.minCutoffHz, params.beta, 1.0, params.speedFloorPx);
}

void HeadPointer::setWindow(const QRectF &window) {
    if (window.isEmpty())
        return;
    m_window = window;
    m_output = window.center();
    m_fx.reset();
    m_fy.reset();
}

void HeadPointer::recentre() {
    m_haveNeutral = false;
    m_neutralCount = 0;
    m_neutralXs.clear();
    m_neutralYs.clear();
}

void HeadPointer::faceLost() {
    m_active = false;
    m_eyes = 0;
    m_fx.reset();
    m_fy.reset();
}

std::optional<QPointF> HeadPointer::update(const FaceMeasures &m, std::int64_t timeMs,
                                           bool frozen) {
    m_active = false;
    if (!m.valid || m.eyeDistance <= 0)
        return std::nullopt;
    const bool pose = m_params.source == PointerSource::Pose;
    if (pose && !m.poseValid)
        return std::nullopt;
    // The source's position, and how much of it is one eye distance of nose travel.
    const double sx = pose ? m.facingX : m.noseX;
    const double sy = pose ? m.facingY : m.noseY;
    const double unit = pose ? 1.0 / kPoseDepth : m.eyeDistance;
    if (!m_haveNeutral) {
        if (++m_neutralCount <= kSettleFrames)
            return std::nullopt;
        m_neutralXs.push_back(sx);
        m_neutralYs.push_back(sy);
        if (static_cast<int>(m_neutralXs.size()) < kNeutralFrames)
            return std::nullopt;
        const auto median = [](std::vector<double> v) {
            std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2),
                             v.end());
            return v[v.size() / 2];
        };
        m_neutralX = median(m_neutralXs);
        m_neutralY = median(m_neutralYs);
        m_haveNeutral = true;
        m_fx.reset();
        m_fy.reset();
    }
    // Displacement in eye distances, so that leaning closer to the camera (the face grows)
    // does not change the speed.
    const double dx = (sx - m_neutralX) / unit;
    const double dy = (sy - m_neutralY) / unit;
    // Not mirrored: turning to one's left moves the nose to the right of the picture, and the
    // pointer must go left (towards the person's left on the screen in front of them).
    const double sign = m_params.mirrored ? 1.0 : -1.0;
    const QPointF c = m_window.center();
    const double tx = c.x() + sign * dx * m_window.width() / m_params.rangeX;
    const double ty = c.y() + dy * m_window.height() / m_params.rangeY;
    // The face's size sets how steady the pointer must be held (Params::steadyEyesPx).
    m_eyes = m_eyes > 0 ? m_eyes + 0.05 * (m.eyeDistance - m_eyes) : m.eyeDistance;
    const double steady =
        m_params.steadyEyesPx > 0 ? std::max(1.0, m_params.steadyEyesPx / m_eyes) : 1.0;
    m_fx.setSpeedFloor(m_params.speedFloorPx * steady);
    m_fy.setSpeedFloor(m_params.speedFloorPx * steady);
    const double deadZone = m_params.deadZonePx * steady;
    const double fx = m_fx.filter(tx, timeMs);
    const double fy = m_fy.filter(ty, timeMs);
    if (frozen || m_paused)
        return std::nullopt;
    m_active = true;
    // The target is held inside the window before the dead zone is applied: a head turned
    // past the edge keeps the pointer at the edge, still, instead of letting the other axis's
    // noise through because the distance to an unreachable target never falls below the zone.
    const double cx = std::clamp(fx, m_window.left(), m_window.right() - 1);
    const double cy = std::clamp(fy, m_window.top(), m_window.bottom() - 1);
    const double ex = cx - m_output.x(), ey = cy - m_output.y();
    const double e = std::hypot(ex, ey);
    if (e <= deadZone)
        return std::nullopt;
    // Follow the target up to the dead zone's edge: no jump when the pointer starts moving.
    const double k = (e - deadZone) / e;
    QPointF next(m_output.x() + k * ex, m_output.y() + k * ey);
    // A target past an edge takes the pointer all the way to it: the corners are reachable.
    if (cx != fx)
        next.setX(cx);
    if (cy != fy)
        next.setY(cy);
    next.setX(std::clamp(next.x(), m_window.left(), m_window.right() - 1));
    next.setY(std::clamp(next.y(), m_window.top(), m_window.bottom() - 1));
    if (next == m_output)
        return std::nullopt;
    m_output = next;
    return m_output;
}

} // namespace quadrobot::facegesture
