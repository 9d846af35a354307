#pragma once
/// Where a cluster stands on the ground (beyond the paper, issue 16). The paper measures a
/// track at its centroid (Section III-G), but the points of a solid are those of its near side,
/// so their centroid lies in front of its centre: by about 0.1-0.15 m for a person, 0.9 m for a
/// hospital bed seen end on, and by an amount that changes as the view does. The rays from the
/// camera that graze a footprint touch it at its left and right silhouette; for a centrally
/// symmetric footprint (an ellipse, a rectangle, in any orientation) these two points lie
/// opposite each other, so their midpoint is its centre.
#include <string>
#include <vector>

#include "dynobs/core/types.hpp"

namespace dynobs {

struct GroundPositionConfig {
    /// "silhouette": the midpoint of the cluster's left and right silhouette as the camera sees
    /// them; "centroid": the mean of its points, as in the paper.
    std::string method{"silhouette"};
    /// Each silhouette point is the mean of this fraction of the cluster's points: those of
    /// smallest (largest) bearing from the camera [0..0.5].
    double silhouette_fraction{0.2};
    /// A silhouette within this of the image's left or right edge is the edge, not the object's:
    /// such a cluster is placed at its centroid [px].
    double border_margin_px{8.0};
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const GroundPositionConfig& config);

/// The x-y ground position [m, world frame] of the cluster `c` of `points` (world frame), seen
/// by `camera` at T_world_camera; the centroid's x-y for "centroid", for a cluster cut by the
/// image's left or right edge, and for one with a point beside or behind the camera.
Eigen::Vector2f GroundPosition(const Cloud& points, const Cluster& c, const PinholeCamera& camera,
                               const Eigen::Isometry3f& T_world_camera,
                               const GroundPositionConfig& config);

}  // namespace dynobs
