// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/vision/tabletop_detector.h"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace quadrobot::vision::detail {

/// A cluster recognised as one of the models.
struct ModelMatch {
    int model = -1;           ///< index in the order the models were added
    int correspondences = 0;  ///< SHOT matches in the geometrically consistent group
    float explained = 0.0F;   ///< share of the cluster within fitDistance x 2 of the posed model
    Eigen::Matrix4f pose = Eigen::Matrix4f::Identity(); ///< model frame -> camera frame, m
    Eigen::Vector3f centre{0, 0, 0}; ///< centre of the model's bounding box, camera frame, m
    Eigen::Vector3f size{0, 0, 0};   ///< the model's bounding box extents in its frame, m
};

/// Stage 4 of thesis fig. 4.7: local 3-D descriptor matching of a cluster against model
/// clouds. SHOT descriptors (Tombari et al. 2010) at uniformly sampled keypoints, nearest
/// model descriptor per scene keypoint, geometric-consistency grouping of the
/// correspondences (Chen and Bhanu 2007) giving a pose, then a check that the posed model
/// explains the cluster. PCL lives in pcl_classify.cpp only.
class ModelClassifier {
public:
    explicit ModelClassifier(const TabletopDetector::Params &params);
    ~ModelClassifier();
    ModelClassifier(const ModelClassifier &) = delete;
    ModelClassifier &operator=(const ModelClassifier &) = delete;

    /// Computes the model's keypoints and descriptors once; false (and nothing added) when
    /// the model has too few points to describe.
    bool addModel(const ObjectModel &model);
    std::size_t size() const;
    const std::string &name(int model) const;

    /// The best-explained model for a cluster (camera-frame points, m), or nullopt when no
    /// model passes the correspondence and explanation thresholds. A cluster that matches
    /// one of the previous frame's (centroid within 1 cm, point count within 15 %) gets that
    /// frame's answer back, moved by the centroid shift, without new descriptors.
    std::optional<ModelMatch> classify(const std::vector<Eigen::Vector3f> &cluster);
    /// Starts a new frame: the answers of the frame before become the reusable ones.
    void beginFrame();

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace quadrobot::vision::detail
