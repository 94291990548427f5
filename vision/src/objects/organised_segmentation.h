// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/vision/tabletop_detector.h"

#include <vector>

namespace quadrobot::vision::detail {

/// Stage 3 of thesis fig. 4.7 on an organised frame: splits the foreground pixels (indices
/// into frame.points, above the table) into one cluster per object. Neighbouring pixels
/// link when closer than params.clusterTolerance (scaled by depth²), except across concave
/// creases (where two touching or stacked objects meet), which are found from per-pixel
/// normals and act as barriers; barrier pixels then join the cluster next to them. Clusters
/// smaller than params.minClusterPoints merge into a touching cluster or are dropped.
/// Returns the clusters as indices into frame.points. No PCL here (fast to compile).
std::vector<std::vector<int>> segmentOrganised(const RgbdFrame &frame,
                                               const std::vector<int> &foreground,
                                               const TabletopDetector::Params &params);

} // namespace quadrobot::vision::detail
