#pragma once
/// DBSCAN (Ester et al. 1996) on 3-D points, Euclidean metric, neighbourhoods from a hash grid.
#include <string>
#include <vector>

#include "dynobs/core/types.hpp"

namespace dynobs {

struct DbscanConfig {
    /// Neighbourhood radius [m]: three voxels of l_l = 0.05 m, so surfaces stay connected across
    /// one missing voxel while people 0.3 m apart stay separate.
    double eps_m{0.15};
    /// Points within eps (the point itself included) that make a core point.
    int min_points{10};
    /// Clusters with fewer points are dropped to noise before tracking: fragments (a foot, a
    /// stereo streak) that would each become an object of their own.
    int min_cluster_points{20};
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const DbscanConfig& config);

/// One label per input point: cluster id 0..n-1 in order of first seed, or kNoise. Border
/// points go to the first cluster that reaches them, so the result is deterministic (and equal
/// to the textbook O(n^2) algorithm run in index order). Points must be finite, as h^s is.
std::vector<int> Dbscan(const Cloud& points, const DbscanConfig& config);

}  // namespace dynobs
