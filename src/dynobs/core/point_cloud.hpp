#pragma once
/// Disparity -> 3-D points (paper Section III-A): z = fx * b / d, then the pinhole back-projection.
#include "dynobs/core/stereo.hpp"
#include "dynobs/core/types.hpp"

namespace dynobs {

/// Points of the valid pixels in the camera frame [m], skipping every `stride`-th pixel
/// (stride 1 = all). Pixels with disparity <= min_disparity_px are dropped.
Cloud DisparityToCloud(const DisparityImage& disparity, const PinholeCamera& camera_at_disparity,
                       int stride = 1, float min_disparity_px = 0.f);

/// The same into `points`, replacing its contents and keeping its capacity, so that a caller
/// that hands back the previous frame's cloud allocates nothing.
void DisparityToCloud(const DisparityImage& disparity, const PinholeCamera& camera_at_disparity,
                      Cloud& points, int stride = 1, float min_disparity_px = 0.f);

/// p_world = T_world_camera * p for every point.
Cloud TransformCloud(const Cloud& points, const Eigen::Isometry3f& T_world_camera);

}  // namespace dynobs
