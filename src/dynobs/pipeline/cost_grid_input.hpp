#pragma once
/// What the cost grid (Section III-H) takes from a processed frame.
#include "dynobs/core/cost_grid.hpp"
#include "dynobs/pipeline/pipeline.hpp"

namespace dynobs {

/// What the cost grid takes from a frame (Section III-H): points of static objects, points of
/// uncertain objects and of no object, and the moving objects with their Kalman state.
struct CostGridInput {
    Cloud static_points, uncertain_points;
    std::vector<DynamicObstacle> dynamic;
};
CostGridInput MakeCostGridInput(const FrameResult& result);

/// Every stride-th camera point with 0 < z <= max_depth_m, in the world frame: the clearing rays
/// of the static layer (ground points included).
Cloud ClearingPoints(const Cloud& points_camera, const Eigen::Isometry3f& T_world_camera,
                     double max_depth_m, int stride);

}  // namespace dynobs
