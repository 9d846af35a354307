#pragma once
/// People boxes <-> 3-D clusters (paper Sections III-C1 and III-E): association of a box to the
/// cluster with the most points projecting inside it, and the refinement of clusters by boxes.
#include <optional>
#include <string>
#include <vector>

#include "dynobs/core/types.hpp"

namespace dynobs {

struct BoxRefinementConfig {
    /// A cluster whose fraction of points inside its associated box is below this is separated
    /// into its in-box part and the rest (a person next to a wall or a table) [0..1].
    double min_inside_fraction{0.6};
    /// Fewest points of a cluster inside a box for the box to be associated with it [points].
    int min_points_in_box{10};
    /// Parts smaller than this after a split are dropped to noise [points].
    int min_part_points{10};
    /// Beyond the paper: a point counts as inside a box only at a depth where the box's height
    /// is a person's stature, between min_person_height_m and this: the wall far behind a person,
    /// or seen through the box of one leaving the view, is no part of her [m].
    double max_person_height_m{2.4};
    /// The least stature of that rule (a child; a box cut by the image's top or bottom edge
    /// sets no lower bound) [m].
    double min_person_height_m{0.8};
};

/// A point's pixel in the left image and its depth along the camera's z axis.
struct ImagePoint {
    Eigen::Vector2f uv{Eigen::Vector2f::Zero()};  ///< [px]
    float depth_m{0.f};                           ///< [m]
};
using ImagePoints = std::vector<std::optional<ImagePoint>>;

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const BoxRefinementConfig& config);

/// Pixel and depth of every world point in the camera (nullopt behind the camera). Pixels
/// outside the image are kept: the boxes decide what counts.
ImagePoints ProjectToImage(const Cloud& points_world, const PinholeCamera& camera,
                           const Eigen::Isometry3f& T_world_camera);

/// For each box, the index of the cluster with the most points inside it (at least
/// min_points_in_box), or -1. A point is inside a box when its pixel is and its depth makes the
/// box's height a stature in [min_person_height_m, max_person_height_m] with camera.fy.
/// `pixels` is ProjectToImage of the cloud the clusters index, in `camera`.
std::vector<int> AssociateBoxes(const std::vector<Box2D>& boxes,
                                const std::vector<Cluster>& clusters, const ImagePoints& pixels,
                                const PinholeCamera& camera, const BoxRefinementConfig& config);

/// Splits clusters associated with more than one box (each point goes to the box it is inside,
/// as AssociateBoxes counts it; a point inside several or none goes to the part whose centroid of
/// exclusive in-box points is nearest in the world x-y plane, as people stand upright), and
/// separates a cluster (or such a part) whose fraction inside its single box is below
/// min_inside_fraction into the in-box part and the rest. Parts below min_part_points are dropped
/// (noise). Clusters with no box are returned unchanged. Output follows the input order; it indexes
/// `points`.
std::vector<Cluster> RefineClustersWithBoxes(const Cloud& points,
                                             const std::vector<Cluster>& clusters,
                                             const std::vector<Box2D>& boxes,
                                             const ImagePoints& pixels, const PinholeCamera& camera,
                                             const BoxRefinementConfig& config);

}  // namespace dynobs
