// SPDX-License-Identifier: GPL-3.0-or-later
#include "tableframe.h"

#include <cmath>

namespace quadrobot::plugins {
namespace {
// |cos| of the angle between the camera's x axis and the normal above which the projection
// of x is too short to give a stable direction: cos 82° ≈ 0.99, i.e. within 8° of the normal.
constexpr float kParallelCos = 0.99F;
} // namespace

std::optional<TableFrame> TableFrame::fromPlane(const Eigen::Vector4f &coefficients) {
    Eigen::Vector3f n = coefficients.head<3>();
    float d = coefficients[3];
    const float length = n.norm();
    if (!(length > 1e-6F) || !std::isfinite(length) || !std::isfinite(d))
        return std::nullopt;
    n /= length;
    d /= length;
    // The detector's normal points towards the camera (n·0 + d > 0); keep that as "up" even
    // if a caller passes the plane the other way round.
    if (d < 0) {
        n = -n;
        d = -d;
    }
    const Eigen::Vector3f cameraX = Eigen::Vector3f::UnitX();
    const Eigen::Vector3f reference =
        std::abs(cameraX.dot(n)) < kParallelCos ? cameraX : Eigen::Vector3f::UnitZ();
    const Eigen::Vector3f x = (reference - reference.dot(n) * n).normalized();
    const Eigen::Vector3f y = n.cross(x);
    TableFrame f;
    f.m_axes.col(0) = x;
    f.m_axes.col(1) = y;
    f.m_axes.col(2) = n;
    // The camera centre (origin) is at distance d above the plane along n.
    f.m_origin = -d * n;
    return f;
}

Eigen::Vector3f TableFrame::toTable(const Eigen::Vector3f &cameraPoint) const {
    return m_axes.transpose() * (cameraPoint - m_origin);
}

} // namespace quadrobot::plugins
