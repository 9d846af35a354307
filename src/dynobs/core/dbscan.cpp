#include "dynobs/core/dbscan.hpp"

#include <algorithm>
#include <cmath>

#include "dynobs/core/point_grid.hpp"

namespace dynobs {
std::string Validate(const DbscanConfig& config) {
    if (!std::isfinite(config.eps_m) || config.eps_m <= 0.0)
        return "eps_m must be positive and finite";
    if (config.min_points < 1) return "min_points must be >= 1";
    if (config.min_cluster_points < 1) return "min_cluster_points must be >= 1";
    return "";
}

std::vector<int> Dbscan(const Cloud& points, const DbscanConfig& config) {
    const float eps = static_cast<float>(config.eps_m);
    const PointGrid grid(points, eps);
    return DbscanLabels(
        points.size(), config.min_points,
        [&](int i) {
            return grid.CountWithin(points[static_cast<size_t>(i)], eps, config.min_points) >=
                   config.min_points;
        },
        [&](int i, std::vector<int>& out) {
            out.clear();
            grid.CollectWithin(points[static_cast<size_t>(i)], eps, out);
        });
}

std::vector<Cluster> LargeClusters(const Cloud& points, const std::vector<int>& labels,
                                   const DbscanConfig& config) {
    std::vector<Cluster> clusters = ClustersFromLabels(points, labels);
    const auto min_size = static_cast<size_t>(config.min_cluster_points);
    clusters.erase(std::remove_if(clusters.begin(), clusters.end(),
                                  [&](const Cluster& c) { return c.indices.size() < min_size; }),
                   clusters.end());
    return clusters;
}

}  // namespace dynobs
