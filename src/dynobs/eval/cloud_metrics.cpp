#include "dynobs/eval/cloud_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nanoflann.hpp>

namespace dynobs {
namespace {

/// nanoflann's dataset adaptor over a Cloud (kept by reference).
struct CloudAdaptor {
    const Cloud& points;
    size_t kdtree_get_point_count() const { return points.size(); }
    float kdtree_get_pt(size_t i, size_t dim) const { return points[i][static_cast<int>(dim)]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
        return false;
    }
};

using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, CloudAdaptor>,
                                        CloudAdaptor, 3>;

}  // namespace

std::vector<double> CloudMetricsConfig::DefaultBinEdges() {
    std::vector<double> edges;
    for (int i = 0; i <= 32; ++i) edges.push_back(0.05 * i);
    return edges;
}

std::string Validate(const CloudMetricsConfig& config) {
    if (!(std::isfinite(config.inlier_distance_m) && config.inlier_distance_m >= 0.0))
        return "inlier_distance_m must be a finite distance >= 0 m";
    const std::vector<double>& e = config.bin_edges_m;
    if (e.size() < 2) return "bin_edges_m needs at least two edges";
    if (!(std::isfinite(e.front()) && e.front() >= 0.0))
        return "bin_edges_m must start at a finite value >= 0 m";
    for (size_t i = 1; i < e.size(); ++i)
        if (!(std::isfinite(e[i]) && e[i] > e[i - 1]))
            return "bin_edges_m must be finite and strictly increasing (edge " + std::to_string(i) +
                   ")";
    return {};
}

std::vector<double> NearestNeighbourDistances(const Cloud& from, const Cloud& to) {
    std::vector<double> distances(from.size(), std::numeric_limits<double>::infinity());
    if (to.empty()) return distances;
    const CloudAdaptor adaptor{to};
    KdTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    tree.buildIndex();
    for (size_t i = 0; i < from.size(); ++i) {
        size_t index = 0;
        float squared = 0.f;
        nanoflann::KNNResultSet<float> result(1);
        result.init(&index, &squared);
        tree.findNeighbors(result, from[i].data(), nanoflann::SearchParams());
        // Recompute in double from the found pair: nanoflann accumulates in float.
        distances[i] = (from[i].cast<double>() - to[index].cast<double>()).norm();
    }
    return distances;
}

Histogram MakeHistogram(const std::vector<double>& values, const std::vector<double>& edges_m) {
    Histogram h;
    h.edges_m = edges_m;
    h.counts.assign(edges_m.size() - 1, 0);
    for (const double v : values) {
        if (v < edges_m.front()) {
            ++h.underflow;
        } else if (!(v < edges_m.back())) {
            ++h.overflow;
        } else {
            // The first edge above v closes v's bin.
            const auto above = std::upper_bound(edges_m.begin(), edges_m.end(), v);
            ++h.counts[static_cast<size_t>(above - edges_m.begin() - 1)];
        }
    }
    return h;
}

DistanceSummary Summarise(const std::vector<double>& distances, const CloudMetricsConfig& config) {
    DistanceSummary s;
    s.count = static_cast<int>(distances.size());
    s.histogram = MakeHistogram(distances, config.bin_edges_m);
    if (distances.empty()) return s;
    const auto within = std::count_if(distances.begin(), distances.end(),
                                      [&](double d) { return d <= config.inlier_distance_m; });
    s.fraction_within = static_cast<double>(within) / static_cast<double>(distances.size());
    std::vector<double> finite;
    for (const double d : distances)
        if (std::isfinite(d)) finite.push_back(d);
    if (finite.empty()) return s;
    double sum = 0.0;
    for (const double d : finite) sum += d;
    s.mean_m = sum / static_cast<double>(finite.size());
    // Median: the lower middle element for an even count (no averaging, so it is a distance).
    const auto middle = finite.begin() + static_cast<std::ptrdiff_t>((finite.size() - 1) / 2);
    std::nth_element(finite.begin(), middle, finite.end());
    s.median_m = *middle;
    return s;
}

CloudComparison CompareClouds(const Cloud& camera, const Cloud& ground_truth,
                              const CloudMetricsConfig& config) {
    return {Summarise(NearestNeighbourDistances(camera, ground_truth), config),
            Summarise(NearestNeighbourDistances(ground_truth, camera), config)};
}

DistanceSummary StaticPrecision(const Cloud& static_points, const Cloud& static_map,
                                const CloudMetricsConfig& config) {
    return Summarise(NearestNeighbourDistances(static_points, static_map), config);
}

}  // namespace dynobs
