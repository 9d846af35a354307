#pragma once
/// Point-cloud metrics of the paper's Section IV: nearest-neighbour distances d from one cloud to
/// another, their histogram (Fig. 8, Fig. 9), accuracy (camera -> ground truth), completeness
/// (ground truth -> camera) and the static precision of Section IV-C2 (fraction of the static
/// camera points with d <= l_e). Pure functions; exact nearest neighbours through a k-d tree.
#include <optional>
#include <string>
#include <vector>

#include "dynobs/core/types.hpp"

namespace dynobs {

struct CloudMetricsConfig {
    /// l_e: a point with d <= this counts as correct (paper: l_e = l_c / 2 = 0.4 m) [m].
    double inlier_distance_m{0.4};
    /// Histogram bin edges, strictly increasing, first >= 0 [m]; bin i is [e_i, e_i+1). The
    /// default: 0.05 m bins up to 1.6 m (twice the paper's accuracy limit l_c = 0.8 m).
    std::vector<double> bin_edges_m{DefaultBinEdges()};

    static std::vector<double> DefaultBinEdges();
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const CloudMetricsConfig& config);

/// Distance from each point of `from` to its nearest point of `to` [m]; +inf for every point
/// when `to` is empty. Exact (k-d tree), O(|from| log |to|).
std::vector<double> NearestNeighbourDistances(const Cloud& from, const Cloud& to);

/// Counts of values per bin; values below the first edge go to `underflow`, values at or above
/// the last edge (including +inf) to `overflow`.
struct Histogram {
    std::vector<double> edges_m;
    std::vector<int> counts;  ///< edges_m.size() - 1 bins
    int underflow{0}, overflow{0};
};

/// The histogram of `values` over `edges_m` (strictly increasing, at least two edges).
Histogram MakeHistogram(const std::vector<double>& values, const std::vector<double>& edges_m);

/// Summary of a set of nearest-neighbour distances. Statistics are nullopt for no distances;
/// mean and median are over the finite distances only (nullopt when there are none).
struct DistanceSummary {
    int count{0};
    std::optional<double> mean_m, median_m;
    std::optional<double> fraction_within;  ///< fraction of all distances <= inlier_distance_m
    Histogram histogram;
};

/// Summarises `distances` with config's l_e and bin edges (Validate(config) must be empty).
DistanceSummary Summarise(const std::vector<double>& distances, const CloudMetricsConfig& config);

/// Accuracy: d from each camera point to the ground truth. Completeness: d from each ground-truth
/// point to the camera cloud (Section IV-B).
struct CloudComparison {
    DistanceSummary accuracy;
    DistanceSummary completeness;
};

CloudComparison CompareClouds(const Cloud& camera, const Cloud& ground_truth,
                              const CloudMetricsConfig& config);

/// Static precision (Section IV-C2): the accuracy summary of the static-classified points; its
/// fraction_within is the precision.
DistanceSummary StaticPrecision(const Cloud& static_points, const Cloud& static_map,
                                const CloudMetricsConfig& config);

}  // namespace dynobs
