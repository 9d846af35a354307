#pragma once
/// Point-cloud filtering (paper Section III-B): the dense cropped cloud h^d and the filtered cloud
/// h^s.
#include <string>

#include "dynobs/core/types.hpp"

namespace dynobs {

struct FilterConfig {
    double max_depth_m{5.0};    ///< l_d: camera-frame depth limit [m]
    double min_height_m{0.15};  ///< l_g: points at or below this world height are ground [m]
    double max_height_m{1.8};   ///< l_h: points above this world height are ceiling [m]
    double voxel_size_m{0.05};  ///< l_l: voxel-filter leaf size [m]
    int min_neighbors{30};      ///< l_n: fewer neighbours within l_r: removed [points]
    double radius_m{0.5};       ///< l_r: radius of the outlier test [m]
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const FilterConfig& config);

/// Keeps camera-frame points with 0 < z <= max_depth_m.
Cloud CropDepth(const Cloud& points_camera, double max_depth_m);

/// Keeps world-frame points with min_height_m < z <= max_height_m.
Cloud CropHeight(const Cloud& points_world, double min_height_m, double max_height_m);

/// One point per occupied voxel of side leaf_m (voxel index floor(p * (1 / leaf)) in float, as
/// pcl::VoxelGrid): the centroid of its points. Output ordered by voxel index (x fastest, then
/// y, then z), so it is deterministic. Non-finite points are skipped, as in PCL; |p| / leaf must
/// stay below 2^31.
Cloud VoxelFilter(const Cloud& points, double leaf_m);

/// Removes points with fewer than min_neighbors other points within radius_m (inclusive; a
/// duplicate of the point counts as another point), as pcl::RadiusOutlierRemoval (1.13) with
/// setMinNeighborsInRadius(min_neighbors). Points must be finite. Keeps input order.
Cloud RadiusOutlierRemoval(const Cloud& points, double radius_m, int min_neighbors);

struct FilteredClouds {
    Cloud dense;     ///< h^d: depth- and height-cropped, world frame
    Cloud filtered;  ///< h^s: h^d after the voxel and radius filters, world frame
};

/// The whole chain of Section III-B on a camera-frame cloud: CropDepth (camera frame), transform
/// to the world frame, CropHeight -> h^d; VoxelFilter, RadiusOutlierRemoval -> h^s.
FilteredClouds FilterCloud(const Cloud& points_camera, const Eigen::Isometry3f& T_world_camera,
                           const FilterConfig& config);

}  // namespace dynobs
