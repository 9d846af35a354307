#include "dynobs/core/dbscan.hpp"

#include <cmath>

#include "dynobs/core/point_grid.hpp"

namespace dynobs {
namespace {

/// Label of a point not yet reached by the outer loop or by a cluster expansion.
constexpr int kUnvisited = -2;

/// Grows cluster `id` from the core point `seed` (Ester et al. 1996, ExpandCluster). A point is
/// labelled when it is first pushed, so each point is queued and queried at most once; noise
/// points reached here become border points of this cluster and are not expanded.
void ExpandCluster(const Cloud& points, const PointGrid& grid, float eps, int min_points, int seed,
                   int id, std::vector<int>& labels, std::vector<int>& neighbours) {
    std::vector<int> queue{seed};
    labels[static_cast<size_t>(seed)] = id;
    for (size_t head = 0; head < queue.size(); ++head) {
        const int q = queue[head];
        neighbours.clear();
        grid.VisitWithin(points[static_cast<size_t>(q)], eps, [&](int j) {
            neighbours.push_back(j);
            return true;
        });
        if (static_cast<int>(neighbours.size()) < min_points) continue;  // border point
        for (const int j : neighbours) {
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

}  // namespace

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
    std::vector<int> labels(points.size(), kUnvisited);
    std::vector<int> neighbours;
    int next_id = 0;
    // Seeds in index order make cluster ids and border assignment deterministic.
    for (size_t i = 0; i < points.size(); ++i) {
        if (labels[i] != kUnvisited) continue;
        const int count = grid.CountWithin(points[i], eps, config.min_points);
        if (count < config.min_points) {
            labels[i] = kNoise;
            continue;
        }
        ExpandCluster(points, grid, eps, config.min_points, static_cast<int>(i), next_id++, labels,
                      neighbours);
    }
    return labels;
}

}  // namespace dynobs
