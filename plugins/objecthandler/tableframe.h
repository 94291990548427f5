// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>

namespace quadrobot::plugins {

/// The table frame of the robotic-arm hand-off (docs/actions.md "Robotic-arm hand-off"),
/// made from the dominant plane the tabletop detector found, n·p + d = 0 in the camera frame
/// (x right, y down, z forward, metres) with n pointing towards the camera:
///  - origin: the foot of the perpendicular from the camera centre onto the plane (the
///    point of the table straight "below" the camera; defined for any camera pose);
///  - z: the plane's unit normal, pointing up out of the table (towards the camera);
///  - x: the camera's x axis (right in the image) projected onto the plane; when that axis
///    is within 8° of the normal (a camera rolled onto its side) the camera's z axis
///    projected onto the plane is used instead;
///  - y = z × x (right-handed; away from the camera for a camera looking down at the table).
/// A point's table-frame z is its height above the table, in metres.
class TableFrame {
public:
    /// nullopt for a degenerate plane (zero normal).
    static std::optional<TableFrame> fromPlane(const Eigen::Vector4f &coefficients);

    /// Camera-frame point -> table frame, metres.
    Eigen::Vector3f toTable(const Eigen::Vector3f &cameraPoint) const;
    /// The frame's axes (columns x, y, z) and origin in the camera frame.
    const Eigen::Matrix3f &axes() const { return m_axes; }
    const Eigen::Vector3f &origin() const { return m_origin; }

private:
    Eigen::Matrix3f m_axes = Eigen::Matrix3f::Identity();
    Eigen::Vector3f m_origin = Eigen::Vector3f::Zero();
};

} // namespace quadrobot::plugins
