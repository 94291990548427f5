// SPDX-License-Identifier: GPL-3.0-or-later
// Foreground segmentation of organised clouds (thesis 4.1.2 stage 3). Plain Euclidean
// clustering (Rusu 2009) merges objects that touch, which is how people put things on a table:
// a can against a box, a can on a biscuit tin. Where two convex objects meet, the surface
// folds inwards; the local convexity criterion of Stein et al. 2014 (LCCP: two surface patches
// with centres x1, x2 and normals n1, n2 are concave when (n2 - n1) . (x2 - x1) < 0) tells such
// a crease from a convex box edge. LCCP applies it between supervoxels; on an organised frame
// the image grid already gives the neighbours, so it is applied between pixels a few pixels
// apart, with normals from box-filtered image gradients (the "average 3D gradient" normals of
// Holzer et al. 2012, as PCL's IntegralImageNormalEstimation computes them). Crease pixels are
// taken out as a barrier (a cut band, not single cut links: one surviving link would merge the
// two objects again), the rest is clustered on the image grid (Trevor et al. 2013), and the
// barrier pixels then join the cluster they touch.
#include "organised_segmentation.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <numeric>

namespace quadrobot::vision::detail {

namespace {

/// Union-find over pixel indices with path halving.
struct DisjointSets {
    std::vector<int> parent;
    explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
    int find(int i) {
        while (parent[std::size_t(i)] != i) {
            parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];
            i = parent[std::size_t(i)];
        }
        return i;
    }
    void unite(int a, int b) {
        a = find(a);
        b = find(b);
        if (a != b)
            parent[std::size_t(std::max(a, b))] = std::min(a, b);
    }
};

// Forward neighbours at 1 and 2 px: each pair is visited once; the 2 px ring bridges single
// missing pixels on dark or shiny surfaces.
constexpr int kLinkOffsets[][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}, {2, 0}, {-2, 1},
                                   {2, 1}, {-2, 2}, {-1, 2}, {0, 2}, {1, 2}, {2, 2}};
constexpr int kRing8[][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, -1}, {1, -1}, {-1, 1}};

} // namespace

std::vector<std::vector<int>> segmentOrganised(const RgbdFrame &frame,
                                               const std::vector<int> &foreground,
                                               const TabletopDetector::Params &params) {
    if (foreground.empty() || !frame.isOrganised())
        return {};
    const int fw = frame.width;
    const int fh = frame.height;

    // Work in the foreground's bounding box (objects cover ~10-20 % of a Kinect frame) plus
    // the margin the normal window and the crease offset reach.
    const int r = std::max(1, params.normalWindow);
    const int k = std::max(1, params.creaseOffset);
    int u0 = fw, v0 = fh, u1 = -1, v1 = -1;
    for (int i : foreground) {
        u0 = std::min(u0, i % fw);
        u1 = std::max(u1, i % fw);
        v0 = std::min(v0, i / fw);
        v1 = std::max(v1, i / fw);
    }
    const int margin = r + k + 2;
    u0 = std::max(0, u0 - margin);
    v0 = std::max(0, v0 - margin);
    u1 = std::min(fw - 1, u1 + margin);
    v1 = std::min(fh - 1, v1 + margin);
    const int w = u1 - u0 + 1;
    const int h = v1 - v0 + 1;
    const auto roi = [&](int i) { return (i / fw - v0) * w + (i % fw - u0); };
    const auto full = [&](int j) { return (j / w + v0) * fw + (j % w + u0); };

    std::vector<std::uint8_t> isFg(std::size_t(w) * h, 0);
    cv::Mat points(h, w, CV_32FC3, cv::Scalar::all(0));
    for (int i : foreground) {
        const int j = roi(i);
        isFg[std::size_t(j)] = 1;
        const RgbdPoint &p = frame.points[std::size_t(i)];
        points.at<cv::Vec3f>(j / w, j % w) = cv::Vec3f(p.x, p.y, p.z);
    }
    const auto at = [&](int j) {
        const cv::Vec3f &p = points.at<cv::Vec3f>(j / w, j % w);
        return Eigen::Vector3f(p[0], p[1], p[2]);
    };
    // Kinect depth steps grow with z² (Khoshelham 2012), so does the link distance.
    const auto tolerance = [&](float z) {
        return params.clusterTolerance * std::max(1.0F, z * z);
    };

    // -- per-pixel normals: central differences along the rows and the columns, only between
    // foreground pixels on the same surface (closer than the link distance per pixel step),
    // summed over a (2r+1)² window, crossed.
    cv::Mat tu(h, w, CV_32FC3, cv::Scalar::all(0));
    cv::Mat tv(h, w, CV_32FC3, cv::Scalar::all(0));
    cv::Mat nu(h, w, CV_32F, cv::Scalar::all(0));
    cv::Mat nv(h, w, CV_32F, cv::Scalar::all(0));
    for (int y = 1; y + 1 < h; ++y)
        for (int x = 1; x + 1 < w; ++x) {
            const int j = y * w + x;
            if (!isFg[std::size_t(j)])
                continue;
            const float tol = 2.0F * tolerance(at(j).z());
            if (isFg[std::size_t(j - 1)] && isFg[std::size_t(j + 1)]) {
                const Eigen::Vector3f d = at(j + 1) - at(j - 1);
                if (d.norm() < tol) {
                    tu.at<cv::Vec3f>(y, x) = cv::Vec3f(d.x(), d.y(), d.z());
                    nu.at<float>(y, x) = 1;
                }
            }
            if (isFg[std::size_t(j - w)] && isFg[std::size_t(j + w)]) {
                const Eigen::Vector3f d = at(j + w) - at(j - w);
                if (d.norm() < tol) {
                    tv.at<cv::Vec3f>(y, x) = cv::Vec3f(d.x(), d.y(), d.z());
                    nv.at<float>(y, x) = 1;
                }
            }
        }
    const cv::Size window(2 * r + 1, 2 * r + 1);
    cv::boxFilter(tu, tu, -1, window, cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
    cv::boxFilter(tv, tv, -1, window, cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
    cv::boxFilter(nu, nu, -1, window, cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
    cv::boxFilter(nv, nv, -1, window, cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
    // A normal needs a third of its window on the surface in both directions, so that pixels
    // at a silhouette (few differences) do not get a normal from two or three noisy steps.
    const float minSupport = float(window.area()) / 3.0F;
    std::vector<Eigen::Vector3f> normal(std::size_t(w) * h, Eigen::Vector3f::Zero());
    std::vector<std::uint8_t> hasNormal(std::size_t(w) * h, 0);
    for (int j = 0; j < w * h; ++j) {
        const int y = j / w;
        const int x = j % w;
        if (!isFg[std::size_t(j)] || nu.at<float>(y, x) < minSupport ||
            nv.at<float>(y, x) < minSupport)
            continue;
        const cv::Vec3f a = tu.at<cv::Vec3f>(y, x);
        const cv::Vec3f b = tv.at<cv::Vec3f>(y, x);
        // x right, y down: tv x tu points towards the camera; flip if the geometry disagrees.
        Eigen::Vector3f n = Eigen::Vector3f(b[0], b[1], b[2]).cross(Eigen::Vector3f(a[0], a[1], a[2]));
        if (n.norm() <= 0.0F)
            continue;
        n.normalize();
        if (n.dot(at(j)) > 0.0F)
            n = -n;
        normal[std::size_t(j)] = n;
        hasNormal[std::size_t(j)] = 1;
    }

    // -- concave creases: pixel p is on one when, for some direction, the pixels k px before
    // and after it have normals that differ by more than the angle and fold towards each other.
    std::vector<std::uint8_t> crease(std::size_t(w) * h, 0);
    if (params.concaveAngleDeg > 0.0F) {
        const float cosMax = std::cos(params.concaveAngleDeg * float(M_PI) / 180.0F);
        constexpr int kDirs[][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const int j = y * w + x;
                if (!isFg[std::size_t(j)])
                    continue;
                for (const auto &d : kDirs) {
                    const int xa = x - k * d[0], ya = y - k * d[1];
                    const int xb = x + k * d[0], yb = y + k * d[1];
                    if (xa < 0 || xb < 0 || xa >= w || xb >= w || ya < 0 || yb < 0 || ya >= h ||
                        yb >= h)
                        continue;
                    const int a = ya * w + xa;
                    const int b = yb * w + xb;
                    if (!hasNormal[std::size_t(a)] || !hasNormal[std::size_t(b)])
                        continue;
                    const Eigen::Vector3f &na = normal[std::size_t(a)];
                    const Eigen::Vector3f &nb = normal[std::size_t(b)];
                    if (na.dot(nb) > cosMax)
                        continue;
                    if ((nb - na).dot(at(b) - at(a)) < 0.0F) {
                        crease[std::size_t(j)] = 1;
                        break;
                    }
                }
            }
    }

    // -- Euclidean clustering of the pixels off the creases on the image grid.
    DisjointSets sets(std::size_t(w) * h);
    const auto linked = [&](int a, int b) {
        const Eigen::Vector3f pa = at(a);
        const float tol = tolerance(pa.z());
        return (at(b) - pa).squaredNorm() <= tol * tol;
    };
    for (int j = 0; j < w * h; ++j) {
        if (!isFg[std::size_t(j)] || crease[std::size_t(j)])
            continue;
        const int x = j % w;
        const int y = j / w;
        for (const auto &o : kLinkOffsets) {
            const int xn = x + o[0];
            const int yn = y + o[1];
            if (xn < 0 || xn >= w || yn >= h)
                continue;
            const int jn = yn * w + xn;
            if (isFg[std::size_t(jn)] && !crease[std::size_t(jn)] && linked(j, jn))
                sets.unite(j, jn);
        }
    }
    std::vector<int> label(std::size_t(w) * h, -1);
    int count = 0;
    std::vector<int> rootLabel(std::size_t(w) * h, -1);
    for (int j = 0; j < w * h; ++j) {
        if (!isFg[std::size_t(j)] || crease[std::size_t(j)])
            continue;
        const int root = sets.find(j);
        if (rootLabel[std::size_t(root)] < 0)
            rootLabel[std::size_t(root)] = count++;
        label[std::size_t(j)] = rootLabel[std::size_t(root)];
    }

    // -- crease pixels join the cluster they touch, nearest first (breadth-first growth from
    // every cluster at once, through linked neighbours).
    std::deque<int> queue;
    for (int j = 0; j < w * h; ++j)
        if (label[std::size_t(j)] >= 0)
            queue.push_back(j);
    while (!queue.empty()) {
        const int j = queue.front();
        queue.pop_front();
        const int x = j % w;
        const int y = j / w;
        for (const auto &o : kRing8) {
            const int xn = x + o[0];
            const int yn = y + o[1];
            if (xn < 0 || yn < 0 || xn >= w || yn >= h)
                continue;
            const int jn = yn * w + xn;
            if (isFg[std::size_t(jn)] && label[std::size_t(jn)] < 0 && linked(j, jn)) {
                label[std::size_t(jn)] = label[std::size_t(j)];
                queue.push_back(jn);
            }
        }
    }

    // -- fragments below the object size (a crease band that cut off the lip of a box, the
    // inside of a handle) merge into the cluster they share the longest linked border with;
    // fragments touching nothing are dropped, as before.
    std::vector<int> size(static_cast<std::size_t>(count), 0);
    for (int j = 0; j < w * h; ++j)
        if (label[std::size_t(j)] >= 0)
            ++size[std::size_t(label[std::size_t(j)])];
    std::vector<std::map<int, int>> contacts(static_cast<std::size_t>(count));
    for (int j = 0; j < w * h; ++j) {
        const int lj = label[std::size_t(j)];
        if (lj < 0)
            continue;
        const int x = j % w;
        const int y = j / w;
        for (const auto &o : kLinkOffsets) {
            const int xn = x + o[0];
            const int yn = y + o[1];
            if (xn < 0 || xn >= w || yn >= h)
                continue;
            const int jn = yn * w + xn;
            const int ln = label[std::size_t(jn)];
            if (ln >= 0 && ln != lj && linked(j, jn)) {
                ++contacts[std::size_t(lj)][ln];
                ++contacts[std::size_t(ln)][lj];
            }
        }
    }
    DisjointSets merged(static_cast<std::size_t>(count));
    std::vector<int> order(static_cast<std::size_t>(count));
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return size[std::size_t(a)] < size[std::size_t(b)]; });
    std::vector<int> mergedSize = size;
    for (int c : order) {
        const int rc = merged.find(c);
        if (mergedSize[std::size_t(rc)] >= params.minClusterPoints)
            continue;
        int best = -1;
        int bestContacts = 0;
        for (const auto &[other, n] : contacts[std::size_t(c)])
            if (merged.find(other) != rc && n > bestContacts) {
                best = other;
                bestContacts = n;
            }
        if (best < 0)
            continue;
        const int rb = merged.find(best);
        merged.unite(rc, rb);
        mergedSize[std::size_t(merged.find(rc))] =
            mergedSize[std::size_t(rc)] + mergedSize[std::size_t(rb)];
    }

    std::vector<int> clusterOf(static_cast<std::size_t>(count), -1);
    std::vector<std::vector<int>> clusters;
    for (int j = 0; j < w * h; ++j) {
        const int l = label[std::size_t(j)];
        if (l < 0)
            continue;
        const int root = merged.find(l);
        if (clusterOf[std::size_t(root)] < 0) {
            clusterOf[std::size_t(root)] = int(clusters.size());
            clusters.emplace_back();
        }
        clusters[std::size_t(clusterOf[std::size_t(root)])].push_back(full(j));
    }
    clusters.erase(std::remove_if(clusters.begin(), clusters.end(),
                                  [&](const std::vector<int> &c) {
                                      return int(c.size()) < params.minClusterPoints ||
                                             int(c.size()) > params.maxClusterPoints;
                                  }),
                   clusters.end());
    return clusters;
}

} // namespace quadrobot::vision::detail
