#pragma once
/// The top-down plot of one sequence in the layout of the paper's Fig. 7: ground-truth
/// trajectories against the estimated tracks on the ground plane, over the static map and the
/// camera's path.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "dynobs/core/types.hpp"
#include "dynobs/eval/clear_mot.hpp"

namespace dynobs {

struct TrackPlotInput {
    std::string title;
    std::vector<MotPoint> ground_truth;     ///< the counted ground-truth positions [m]
    std::vector<MotPoint> tracks;           ///< the estimated (dynamic, person) tracks [m]
    std::vector<Eigen::Vector2d> camera;    ///< the camera's x-y path [m]
    Cloud static_map;  ///< world points; those 0.2 to 2 m above the floor are the background [m]
};

/// A square BGR plot of size_px: the extent fits the trajectories and the camera path (the map
/// is clipped to it), one metre grid, ground truth as black lines with a dot per position,
/// each track as a coloured line of its own colour, and a legend.
cv::Mat PlotTracksTopDown(const TrackPlotInput& input, int size_px = 640);

}  // namespace dynobs
