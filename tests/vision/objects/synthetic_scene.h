// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A ray-cast virtual Kinect (640x480, f = 525 px) looking down at a finite table with
// cylinders, spheres and boxes standing on it: scenes whose answer is known exactly.

#include "quadrobot/vision/rgbd_source.h"

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace quadrobot::vision::testing {

struct SceneCylinder {
    float a, b; ///< base centre on the table, m (a: camera-right, b: away from camera)
    float radius, height;
    float base = 0.0F; ///< height of its bottom above the table (stacked on a box), m
};
struct SceneSphere {
    float a, b, radius;
};
struct SceneBox {
    float a, b;          ///< footprint centre
    float sa, sb, sh;    ///< extents, m
    float yawDeg = 0.0F; ///< rotation about the table normal
};

struct SyntheticScene {
    float tiltDeg = 45.0F;    ///< camera looks down by this much
    float tableDistance = 1.0F; ///< along the optical axis to the table centre, m
    float tableHalfA = 0.6F, tableHalfB = 0.45F;
    float noise = 0.001F;     ///< depth noise sigma, m
    std::vector<SceneCylinder> cylinders;
    std::vector<SceneSphere> spheres;
    std::vector<SceneBox> boxes;

    /// Table normal (towards the camera) in the camera frame.
    Eigen::Vector3f up() const {
        const float t = tiltDeg * float(M_PI) / 180.0F;
        return {0.0F, -std::cos(t), -std::sin(t)};
    }
    Eigen::Vector3f centre() const { return {0.0F, 0.0F, tableDistance}; }
    Eigen::Vector3f axisA() const { return {1.0F, 0.0F, 0.0F}; }
    Eigen::Vector3f axisB() const { return up().cross(axisA()); }
    /// Camera-frame point of table coordinates (a, b, height h).
    Eigen::Vector3f toCamera(float a, float b, float h) const {
        return centre() + a * axisA() + b * axisB() + h * up();
    }

    RgbdFrame render(unsigned seed = 1) const {
        constexpr int kW = 640, kH = 480;
        constexpr float kF = 525.0F, kCx = 319.5F, kCy = 239.5F;
        RgbdFrame frame;
        frame.width = kW;
        frame.height = kH;
        frame.points.resize(std::size_t(kW * kH));
        frame.origin = "synthetic";
        std::mt19937 rng(seed);
        std::normal_distribution<float> gauss(0.0F, noise);
        const Eigen::Vector3f A = axisA(), B = axisB(), U = up(), C = centre();
        const Eigen::Vector3f o(-A.dot(C), -B.dot(C), -U.dot(C)); // camera in table frame
        const float inf = std::numeric_limits<float>::infinity();
        for (int v = 0; v < kH; ++v) {
            for (int u = 0; u < kW; ++u) {
                const Eigen::Vector3f dc((float(u) - kCx) / kF, (float(v) - kCy) / kF, 1.0F);
                const Eigen::Vector3f d(A.dot(dc), B.dot(dc), U.dot(dc)); // table frame
                float best = inf;
                std::uint8_t r = 0, g = 0, bl = 0;
                auto consider = [&](float t, std::uint8_t cr, std::uint8_t cg, std::uint8_t cb) {
                    if (t > 0.0F && t < best) {
                        best = t;
                        r = cr;
                        g = cg;
                        bl = cb;
                    }
                };
                if (std::abs(d.z()) > 1e-6F) { // table h = 0
                    const float t = -o.z() / d.z();
                    const Eigen::Vector3f p = o + t * d;
                    if (std::abs(p.x()) < tableHalfA && std::abs(p.y()) < tableHalfB)
                        consider(t, 150, 120, 90);
                }
                for (const auto &c : cylinders) {
                    const float ox = o.x() - c.a, oy = o.y() - c.b;
                    const float qa = d.x() * d.x() + d.y() * d.y();
                    const float qb = 2 * (ox * d.x() + oy * d.y());
                    const float qc = ox * ox + oy * oy - c.radius * c.radius;
                    const float disc = qb * qb - 4 * qa * qc;
                    if (disc >= 0) {
                        const float t = (-qb - std::sqrt(disc)) / (2 * qa);
                        const float h = o.z() + t * d.z();
                        if (h >= c.base && h <= c.base + c.height)
                            consider(t, 200, 30, 30);
                    }
                    if (std::abs(d.z()) > 1e-6F) { // top cap
                        const float t = (c.base + c.height - o.z()) / d.z();
                        const float px = o.x() + t * d.x() - c.a, py = o.y() + t * d.y() - c.b;
                        if (px * px + py * py <= c.radius * c.radius)
                            consider(t, 220, 60, 60);
                    }
                }
                for (const auto &s : spheres) {
                    const Eigen::Vector3f oc = o - Eigen::Vector3f(s.a, s.b, s.radius);
                    const float qb = 2 * oc.dot(d), qa = d.squaredNorm();
                    const float disc = qb * qb - 4 * qa * (oc.squaredNorm() - s.radius * s.radius);
                    if (disc >= 0)
                        consider((-qb - std::sqrt(disc)) / (2 * qa), 30, 200, 30);
                }
                for (const auto &bx : boxes) {
                    const float yaw = bx.yawDeg * float(M_PI) / 180.0F;
                    const float cs = std::cos(yaw), sn = std::sin(yaw);
                    // Ray in the box frame (rotated by -yaw about h, origin at footprint centre).
                    const float ox = o.x() - bx.a, oy = o.y() - bx.b;
                    const Eigen::Vector3f lo(cs * ox + sn * oy, -sn * ox + cs * oy, o.z());
                    const Eigen::Vector3f ld(cs * d.x() + sn * d.y(), -sn * d.x() + cs * d.y(),
                                             d.z());
                    const Eigen::Vector3f lmin(-bx.sa / 2, -bx.sb / 2, 0.0F);
                    const Eigen::Vector3f lmax(bx.sa / 2, bx.sb / 2, bx.sh);
                    float tn = -inf, tf = inf;
                    bool hit = true;
                    for (int k = 0; k < 3; ++k) {
                        if (std::abs(ld[k]) < 1e-9F) {
                            if (lo[k] < lmin[k] || lo[k] > lmax[k])
                                hit = false;
                            continue;
                        }
                        float t1 = (lmin[k] - lo[k]) / ld[k], t2 = (lmax[k] - lo[k]) / ld[k];
                        if (t1 > t2)
                            std::swap(t1, t2);
                        tn = std::max(tn, t1);
                        tf = std::min(tf, t2);
                    }
                    if (hit && tn <= tf)
                        consider(tn, 30, 30, 200);
                }
                RgbdPoint &p = frame.points[std::size_t(v * kW + u)];
                if (best == inf) {
                    p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
                    continue;
                }
                // dc has z = 1, so best * dc is the point; depth noise along the ray.
                const float z = best + gauss(rng);
                p.x = dc.x() * z;
                p.y = dc.y() * z;
                p.z = z;
                p.r = r;
                p.g = g;
                p.b = bl;
            }
        }
        return frame;
    }
};

} // namespace quadrobot::vision::testing
