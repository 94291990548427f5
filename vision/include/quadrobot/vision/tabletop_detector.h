// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/vision/rgbd_source.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace quadrobot::vision {

/// What a cluster turned out to be (thesis 4.1.2 stages 4-5).
enum class ObjectShape { Model, Cylinder, Sphere, Box };
const char *shapeName(ObjectShape shape);

/// One detected tabletop object, camera frame, metres.
struct DetectedObject {
    int id = -1;                  ///< stable track id (ObjectTracker); -1 before tracking
    ObjectShape shape = ObjectShape::Box;
    std::string className;        ///< model name when shape == Model, else the shape name
    Eigen::Vector3f position{0, 0, 0}; ///< centre of the fitted shape / box, m
    Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity(); ///< shape axes
    /// Extents along the shape axes, m: box (x, y, z=height above table); cylinder
    /// (2r, 2r, height) with the axis along z; sphere (2r, 2r, 2r).
    Eigen::Vector3f size{0, 0, 0};
    float radius = 0.0F;          ///< cylinder / sphere radius, m (0 for boxes)
    Eigen::Vector3f axis{0, 0, 1}; ///< cylinder axis (unit), camera frame
    float fitInlierRatio = 0.0F;  ///< share of cluster points within the fit's distance
    float modelScore = 0.0F;      ///< share of the cluster on the posed model (shape == Model)
    std::array<std::uint8_t, 3> colour{0, 0, 0}; ///< median RGB of the cluster
    std::vector<int> pointIndices; ///< indices into the input frame's points
};

/// The dominant supporting plane: n·p + d = 0 with n pointing towards the camera.
struct TablePlane {
    bool found = false;
    Eigen::Vector4f coefficients{0, 0, 0, 0};
    std::vector<Eigen::Vector3f> hull; ///< convex hull of the table points, on the plane
    std::vector<int> inliers;          ///< indices of table points in the input frame
};

/// Wall time of each stage, ms (thesis fig. 4.7 boxes).
struct StageTimings {
    double convert = 0;  ///< frame -> PCL cloud
    double plane = 0;    ///< normals + plane segmentation (or RANSAC)
    double prism = 0;    ///< convex hull + points above it
    double cluster = 0;  ///< Euclidean clustering
    double classify = 0; ///< SHOT matching against models
    double shapes = 0;   ///< cylinder / sphere RANSAC and oriented boxes
    double total = 0;
};

/// Everything a stage produced, for visualisation and tuning (thesis 4.1.2).
struct DetectionResult {
    bool ok = false;       ///< false: error says why (empty cloud, no table, ...)
    std::string error;
    double timestamp = 0;  ///< of the input frame, s
    TablePlane table;
    std::vector<int> foreground;            ///< indices above the table hull
    std::vector<std::vector<int>> clusters; ///< indices per Euclidean cluster
    std::vector<DetectedObject> objects;    ///< one per accepted cluster, same order
    StageTimings timings;
};

/// A CAD model for classification: a point cloud sampled from the mesh, metres.
struct ObjectModel {
    std::string name;
    std::vector<Eigen::Vector3f> points;
};

/// Reads a model cloud (.pcd) or samples a mesh (.obj, vertices used as points);
/// nullopt and *error naming the file when it is missing or empty.
std::optional<ObjectModel> loadObjectModel(const std::filesystem::path &path,
                                           std::string *error);

/// The tabletop detection pipeline of thesis fig. 4.6-4.7: dominant plane, points above
/// its convex hull, Euclidean clusters, model classification, cylinder / sphere fits, and
/// a minimal table-aligned box otherwise. Not thread-safe; one instance per worker thread.
class TabletopDetector {
public:
    struct Params {
        // -- background subtraction
        /// Organised clouds: plane search on every n-th row and column (2 -> 320x240 for
        /// a 640x480 Kinect frame), which keeps the table estimate and quarters its cost.
        int planeDecimation = 2;
        /// Points closer than this to the plane belong to it, m. Kinect depth noise at
        /// 1 m is about 3 mm (Khoshelham 2012); 1.5 cm also absorbs a slightly warped table.
        float planeDistance = 0.015F;
        /// Fewest (decimated) points for a plane to count as the table.
        int minPlanePoints = 2000;
        /// Organised segmentation: neighbouring normals within this angle join a plane, deg.
        float planeAngleDeg = 3.0F;
        /// Foreground = points between these heights above the table, m. 1 cm drops the
        /// table noise and fringe; 50 cm is above anything a patient reaches for.
        float minHeight = 0.01F;
        float maxHeight = 0.5F;
        // -- clustering
        /// Euclidean cluster tolerance, m (thesis 4.1.2, stage 3). Organised clouds link
        /// neighbouring pixels (up to 2 px apart, bridging single missing pixels) closer than
        /// this, scaled by depth² (Kinect depth steps grow with z²); 1 cm at 1 m is 3-5x the
        /// point spacing on a slanted surface yet splits objects standing 1 cm apart in depth.
        /// Unorganised clouds use PCL's kd-tree clustering with this tolerance.
        float clusterTolerance = 0.01F;
        /// Organised clouds: pixels on a concave crease (where touching or stacked objects
        /// meet; convex box edges do not count) are a barrier between clusters (Stein et al.
        /// 2014's convexity criterion, see organised_segmentation.cpp). A pixel is on one
        /// when the normals creaseOffset px before and after it fold inwards by more than
        /// this, deg; 0 disables the barrier (plain Euclidean clustering).
        float concaveAngleDeg = 20.0F;
        /// Normals for the crease test are averaged over (2 normalWindow + 1)² px: 7x7 px is
        /// ~1.2 cm on an object at 1 m, wide enough to average Kinect depth noise, narrow
        /// enough for a 4 cm can to keep its curvature.
        int normalWindow = 3;
        /// Distance of the compared normals from the tested pixel, px: beyond the normal
        /// window (so the two do not share points) and a barrier ~2x as wide, which no link
        /// of the 2 px clustering ring can jump.
        int creaseOffset = 4;
        /// Smallest object in points at full resolution; 300 points is a 4 cm object at 1 m.
        int minClusterPoints = 300;
        int maxClusterPoints = 200000;
        // -- shape fits
        /// Points of a cluster used for the RANSAC fits (random subset), for speed.
        int fitSamplePoints = 500;
        /// RANSAC inlier distance, m: ~2x Kinect depth noise at 1 m (Khoshelham 2012), tight
        /// enough that a box corner (radius jumps by 40 %) does not pass for a can.
        float fitDistance = 0.005F;
        /// A fit is accepted when this share of the cluster is on it (for cylinders the
        /// side or the top disc) ...
        float minFitInlierRatio = 0.85F;
        /// ... and the points cover enough of it to tell it from a flat face: the side arc of
        /// a cylinder seen from one side spans up to 180 deg, a 10 cm box face fitted by a
        /// 15 cm-radius cylinder only ~40; a sphere's visible cap reaches 90 deg off the
        /// viewing ray, a face fitted by a big sphere < 25.
        float minCylinderArcDeg = 100.0F;
        float minSphereCapDeg = 45.0F;
        /// Plausible tabletop radii, m (a pill bottle to a large pot).
        float minRadius = 0.015F;
        float maxRadius = 0.15F;
        /// Cylinders must stand within this angle of the table normal, deg (0: any axis).
        float maxCylinderTiltDeg = 25.0F;
        int ransacIterations = 100; ///< 0.8 inliers: a clean 4-point sample in 99.9 % of runs
        // -- classification
        /// Fewest geometrically consistent SHOT correspondences to accept a model: PCL's
        /// correspondence-grouping tutorial accepts 5 on this Kinect data; 8 keeps a few
        /// chance matches on a similar-sized wrong model from forming a group.
        int minModelCorrespondences = 8;
        std::uint32_t randomSeed = 12345; ///< RANSAC seeds, so runs are repeatable
    };

    explicit TabletopDetector(Params params);
    TabletopDetector();
    ~TabletopDetector();
    TabletopDetector(const TabletopDetector &) = delete;
    TabletopDetector &operator=(const TabletopDetector &) = delete;

    const Params &params() const { return m_params; }

    /// Adds a model the classification stage matches clusters against (its SHOT descriptors
    /// are computed here, ~0.1-0.5 s per model); false when it has too few points.
    bool addModel(const ObjectModel &model);
    std::size_t modelCount() const;

    /// Runs the pipeline on one frame. Never throws; bad input gives ok == false.
    DetectionResult detect(const RgbdFrame &frame);

private:
    struct Impl;
    Params m_params;
    std::unique_ptr<Impl> m_impl;
};

} // namespace quadrobot::vision
