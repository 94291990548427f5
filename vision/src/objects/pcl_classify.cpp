// SPDX-License-Identifier: GPL-3.0-or-later
// Model classification of tabletop clusters (thesis 4.1.2 stage 4): "each cluster is compared
// with the CAD models using SHOT descriptors and correspondence grouping". The second of the
// two translation units of the objects area that include PCL (style.md: few of them); it
// follows PCL's correspondence-grouping tutorial, whose model and scene (milk.pcd in
// milk_cartoon_all_small_clorox.pcd) are the acceptance case, and uses its values.
#include "model_classifier.h"

#include <pcl/correspondence.h>
#include <pcl/features/normal_3d.h>
#include <pcl/features/shot.h>
#include <pcl/filters/uniform_sampling.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/recognition/cg/geometric_consistency.h>
#include <pcl/search/kdtree.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace quadrobot::vision::detail {

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Normals = pcl::PointCloud<pcl::Normal>;
using Descriptors = pcl::PointCloud<pcl::SHOT352>;

// Values of PCL's correspondence-grouping tutorial (Tombari's SHOT parameters for Kinect
// data): normals from 10 neighbours; keypoints every 1 cm on the model, every 3 cm in the
// scene; descriptors over a 2 cm support; a correspondence when the squared descriptor
// distance is below 0.25; consensus sets of 1 cm resolution.
constexpr int kNormalNeighbours = 10;
constexpr float kModelSampling = 0.01F;
constexpr float kSceneSampling = 0.03F;
constexpr float kDescriptorRadius = 0.02F;
constexpr float kMaxDescriptorDistance2 = 0.25F;
constexpr double kConsensusSize = 0.01;
// A cluster must be "explained" by the posed model: at least this share of its points within
// 2 x fitDistance of a model point. A right model on a partial view explains nearly all of
// the visible surface; a box posed onto a can, or a can onto a box face, leaves half of it.
constexpr float kMinExplained = 0.6F;
// Clusters outside this range of the model's bounding-box diagonal are not tried: a cluster
// is a partial view (shorter diagonal, down to about half) and carries a fringe of a few mm.
constexpr float kMinDiagonalRatio = 0.5F;
constexpr float kMaxDiagonalRatio = 1.3F;

struct Described {
    Cloud::Ptr cloud{new Cloud};
    Cloud::Ptr keypoints{new Cloud};
    Descriptors::Ptr descriptors{new Descriptors};
};

/// Normals, keypoints and SHOT descriptors of a cloud (tutorial stages 1-3).
Described describe(const Cloud::Ptr &cloud, float sampling) {
    Described d;
    d.cloud = cloud;
    Normals::Ptr normals(new Normals);
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setKSearch(kNormalNeighbours);
    ne.setInputCloud(cloud);
    ne.compute(*normals);

    pcl::UniformSampling<pcl::PointXYZ> sampler;
    sampler.setInputCloud(cloud);
    sampler.setRadiusSearch(sampling);
    sampler.filter(*d.keypoints);

    pcl::SHOTEstimation<pcl::PointXYZ, pcl::Normal, pcl::SHOT352> shot;
    shot.setRadiusSearch(kDescriptorRadius);
    shot.setInputCloud(d.keypoints);
    shot.setInputNormals(normals);
    shot.setSearchSurface(cloud);
    shot.compute(*d.descriptors);
    return d;
}

float diagonal(const Cloud &cloud) {
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9F);
    Eigen::Vector3f hi = Eigen::Vector3f::Constant(-1e9F);
    for (const auto &p : cloud) {
        lo = lo.cwiseMin(p.getVector3fMap());
        hi = hi.cwiseMax(p.getVector3fMap());
    }
    return (hi - lo).norm();
}

} // namespace

struct ModelClassifier::Impl {
    struct Model {
        std::string name;
        Described described;
        pcl::KdTreeFLANN<pcl::SHOT352> descriptorTree;
        float diagonal = 0;
        Eigen::Vector3f centre{0, 0, 0};
        Eigen::Vector3f size{0, 0, 0};
    };
    /// One classified cluster of a frame, for reuse in the next one.
    struct Answer {
        Eigen::Vector3f centroid;
        std::size_t points;
        std::optional<ModelMatch> match;
    };
    explicit Impl(const TabletopDetector::Params &p) : params(p) {}
    const TabletopDetector::Params &params;
    std::vector<std::unique_ptr<Model>> models;
    std::vector<Answer> previous;
    std::vector<Answer> current;

    std::optional<ModelMatch> compute(const std::vector<Eigen::Vector3f> &cluster);
};

void ModelClassifier::beginFrame() {
    m_impl->previous = std::move(m_impl->current);
    m_impl->current.clear();
}

std::optional<ModelMatch> ModelClassifier::classify(const std::vector<Eigen::Vector3f> &cluster) {
    if (m_impl->models.empty() || cluster.empty())
        return std::nullopt;
    // SHOT description of a cluster costs ~50-300 ms (thousands of points, 2 cm supports):
    // too much for every frame at 10 fps. Objects on a table mostly stand still, so a cluster
    // that is where one was a frame ago, with about as many points (1 cm: 3x Kinect noise at
    // 1 m; 15 %: the point count flickers by a few % between frames), keeps its answer.
    Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
    for (const auto &p : cluster)
        centroid += p;
    centroid /= float(cluster.size());
    constexpr float kSameDistance = 0.01F;
    constexpr float kSameCount = 0.15F;
    for (const auto &a : m_impl->previous) {
        if ((a.centroid - centroid).norm() > kSameDistance ||
            std::abs(float(a.points) - float(cluster.size())) > kSameCount * float(a.points))
            continue;
        std::optional<ModelMatch> moved = a.match;
        if (moved) {
            const Eigen::Vector3f shift = centroid - a.centroid;
            moved->pose.block<3, 1>(0, 3) += shift;
            moved->centre += shift;
        }
        m_impl->current.push_back({centroid, cluster.size(), moved});
        return moved;
    }
    std::optional<ModelMatch> match = m_impl->compute(cluster);
    m_impl->current.push_back({centroid, cluster.size(), match});
    return match;
}

ModelClassifier::ModelClassifier(const TabletopDetector::Params &params)
    : m_impl(std::make_unique<Impl>(params)) {}
ModelClassifier::~ModelClassifier() = default;

std::size_t ModelClassifier::size() const { return m_impl->models.size(); }
const std::string &ModelClassifier::name(int model) const {
    return m_impl->models[std::size_t(model)]->name;
}

bool ModelClassifier::addModel(const ObjectModel &model) {
    Cloud::Ptr cloud(new Cloud);
    for (const auto &p : model.points)
        if (p.allFinite())
            cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    if (int(cloud->size()) < 3 * kNormalNeighbours)
        return false;
    auto m = std::make_unique<Impl::Model>();
    m->name = model.name;
    m->described = describe(cloud, kModelSampling);
    // SHOT leaves NaN histograms where the support has too few points; they match nothing.
    Descriptors::Ptr usable(new Descriptors);
    Cloud::Ptr usableKeypoints(new Cloud);
    for (std::size_t i = 0; i < m->described.descriptors->size(); ++i)
        if (std::isfinite((*m->described.descriptors)[i].descriptor[0])) {
            usable->push_back((*m->described.descriptors)[i]);
            usableKeypoints->push_back((*m->described.keypoints)[i]);
        }
    if (usable->empty())
        return false;
    m->described.descriptors = usable;
    m->described.keypoints = usableKeypoints;
    m->descriptorTree.setInputCloud(usable);
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9F);
    Eigen::Vector3f hi = Eigen::Vector3f::Constant(-1e9F);
    for (const auto &p : *cloud) {
        lo = lo.cwiseMin(p.getVector3fMap());
        hi = hi.cwiseMax(p.getVector3fMap());
    }
    m->diagonal = (hi - lo).norm();
    m->centre = 0.5F * (lo + hi);
    m->size = hi - lo;
    m_impl->models.push_back(std::move(m));
    return true;
}

std::optional<ModelMatch>
ModelClassifier::Impl::compute(const std::vector<Eigen::Vector3f> &cluster) {
    if (models.empty() || int(cluster.size()) < 3 * kNormalNeighbours)
        return std::nullopt;
    Cloud::Ptr cloud(new Cloud);
    cloud->reserve(cluster.size());
    for (const auto &p : cluster)
        cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    const float clusterDiagonal = diagonal(*cloud);
    bool anyPlausible = false;
    for (const auto &m : models)
        anyPlausible = anyPlausible || (clusterDiagonal >= kMinDiagonalRatio * m->diagonal &&
                                        clusterDiagonal <= kMaxDiagonalRatio * m->diagonal);
    if (!anyPlausible)
        return std::nullopt; // no model of this size: skip the descriptors altogether

    const Described scene = describe(cloud, kSceneSampling);
    pcl::search::KdTree<pcl::PointXYZ> clusterTree;
    clusterTree.setInputCloud(cloud);
    const float explainDistance = 2.0F * params.fitDistance;

    std::optional<ModelMatch> best;
    for (std::size_t mi = 0; mi < models.size(); ++mi) {
        auto &m = *models[mi];
        if (clusterDiagonal < kMinDiagonalRatio * m.diagonal ||
            clusterDiagonal > kMaxDiagonalRatio * m.diagonal)
            continue;
        // Tutorial stage 4: the nearest model descriptor of each scene descriptor.
        pcl::CorrespondencesPtr corrs(new pcl::Correspondences);
        std::vector<int> index(1);
        std::vector<float> dist2(1);
        for (std::size_t i = 0; i < scene.descriptors->size(); ++i) {
            if (!std::isfinite((*scene.descriptors)[i].descriptor[0]))
                continue;
            if (m.descriptorTree.nearestKSearch((*scene.descriptors)[i], 1, index, dist2) == 1 &&
                dist2[0] < kMaxDescriptorDistance2)
                corrs->emplace_back(index[0], int(i), dist2[0]);
        }
        if (int(corrs->size()) < params.minModelCorrespondences)
            continue;
        // Stage 5: geometric consistency (pairwise distances kept within the consensus size).
        pcl::GeometricConsistencyGrouping<pcl::PointXYZ, pcl::PointXYZ> grouping;
        grouping.setGCSize(kConsensusSize);
        grouping.setGCThreshold(params.minModelCorrespondences);
        grouping.setInputCloud(m.described.keypoints);
        grouping.setSceneCloud(scene.keypoints);
        grouping.setModelSceneCorrespondences(corrs);
        std::vector<Eigen::Matrix4f, Eigen::aligned_allocator<Eigen::Matrix4f>> poses;
        std::vector<pcl::Correspondences> groups;
        grouping.recognize(poses, groups);
        // Verification: how much of the cluster lies on the posed model.
        for (std::size_t g = 0; g < poses.size(); ++g) {
            const Eigen::Matrix4f &pose = poses[g];
            if (!pose.allFinite())
                continue;
            const Eigen::Affine3f a(pose);
            Cloud::Ptr posed(new Cloud);
            posed->reserve(m.described.cloud->size());
            for (const auto &p : *m.described.cloud) {
                const Eigen::Vector3f q = a * p.getVector3fMap();
                posed->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
            }
            pcl::search::KdTree<pcl::PointXYZ> modelTree;
            modelTree.setInputCloud(posed);
            int near = 0;
            // Every 4th cluster point is plenty for a share (clusters have thousands).
            for (std::size_t i = 0; i < cloud->size(); i += 4)
                if (modelTree.nearestKSearch((*cloud)[i], 1, index, dist2) == 1 &&
                    dist2[0] <= explainDistance * explainDistance)
                    ++near;
            const float explained = float(near) / float((cloud->size() + 3) / 4);
            if (explained < kMinExplained || (best && explained <= best->explained))
                continue;
            ModelMatch match;
            match.model = int(mi);
            match.correspondences = int(groups[g].size());
            match.explained = explained;
            match.pose = pose;
            match.centre = a * m.centre;
            match.size = m.size;
            best = match;
        }
    }
    return best;
}

} // namespace quadrobot::vision::detail
