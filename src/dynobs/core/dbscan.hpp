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
    /// Points within eps (the point itself included) that make a core point [points].
    int min_points{10};
    /// Clusters with fewer points are dropped to noise before tracking: fragments (a foot, a
    /// stereo streak) that would each become an object of their own [points].
    int min_cluster_points{20};
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const DbscanConfig& config);

/// One label per input point: cluster id 0..n-1 in order of first seed, or kNoise. Border
/// points go to the first cluster that reaches them, so the result is deterministic (and equal
/// to the textbook O(n^2) algorithm run in index order). Points must be finite, as h^s is.
std::vector<int> Dbscan(const Cloud& points, const DbscanConfig& config);

/// The clusters of `labels` (Dbscan's) with at least config.min_cluster_points points, in
/// label order: the clusters the pipeline tracks.
std::vector<Cluster> LargeClusters(const Cloud& points, const std::vector<int>& labels,
                                   const DbscanConfig& config);

/// DBSCAN's labelling over any neighbourhood search (Ester et al. 1996): Dbscan is this on a
/// hash grid, the PCL baseline on pcl::KdTreeFLANN. is_core(i) tells whether point i has at
/// least min_points neighbours within eps, itself included; neighbours(i, out) replaces `out`
/// (a std::vector<int>) with them. Seeds in index order; a point is labelled when first reached,
/// so each is queued and queried at most once, and noise reached by a cluster becomes its
/// border point without being expanded.
template <typename IsCore, typename Neighbours>
std::vector<int> DbscanLabels(size_t num_points, int min_points, IsCore&& is_core,
                              Neighbours&& neighbours) {
    constexpr int kUnvisited = -2;
    std::vector<int> labels(num_points, kUnvisited);
    std::vector<int> queue, found;
    int next_id = 0;
    for (size_t i = 0; i < num_points; ++i) {
        if (labels[i] != kUnvisited) continue;
        if (!is_core(static_cast<int>(i))) {
            labels[i] = kNoise;
            continue;
        }
        const int id = next_id++;
        labels[i] = id;
        queue.assign(1, static_cast<int>(i));
        for (size_t head = 0; head < queue.size(); ++head) {
            neighbours(queue[head], found);
            if (static_cast<int>(found.size()) < min_points) continue;  // border point
            for (const int j : found) {
                int& label = labels[static_cast<size_t>(j)];
                if (label == kUnvisited) {
                    label = id;
                    queue.push_back(j);
                } else if (label == kNoise) {
                    label = id;  // border: already known not to be core
                }
            }
        }
    }
    return labels;
}

}  // namespace dynobs
