#pragma once
/// A hash grid over a point cloud for fixed-radius neighbour queries: the one neighbourhood
/// structure of the core (radius filter, DBSCAN, voting search, box splitting). A query of
/// radius r visits the (2 ceil(r / cell) + 1)^3 cells around the query point.
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "dynobs/core/types.hpp"

namespace dynobs {

/// Integer cell coordinates packed into one key (21 bits per axis, +-1e6 cells).
std::uint64_t PackCell(int x, int y, int z);

class PointGrid {
public:
    /// Indexes `points` (kept by reference: it must outlive the grid) with cells of cell_size_m.
    PointGrid(const Cloud& points, float cell_size_m);

    /// Calls f(index) for every point within radius_m of q (inclusive) until f returns false.
    /// Returns false when f stopped the visit.
    template <typename F>
    bool VisitWithin(const Eigen::Vector3f& q, float radius_m, F&& f) const {
        const float r2 = radius_m * radius_m;
        // The epsilon keeps a radius equal to the cell size (up to rounding) at one ring of cells.
        const int reach = static_cast<int>(std::ceil(radius_m * inv_cell_ - 1e-4f));
        const Eigen::Vector3i c = CellOf(q);
        for (int dz = -reach; dz <= reach; ++dz)
            for (int dy = -reach; dy <= reach; ++dy)
                for (int dx = -reach; dx <= reach; ++dx) {
                    const auto it = cells_.find(PackCell(c.x() + dx, c.y() + dy, c.z() + dz));
                    if (it == cells_.end()) continue;
                    for (std::uint32_t k = it->second.first; k < it->second.second; ++k) {
                        const int i = order_[k];
                        if ((points_[static_cast<size_t>(i)] - q).squaredNorm() <= r2 && !f(i))
                            return false;
                    }
                }
        return true;
    }

    /// Number of points within radius_m of q, counting at most up to stop_at.
    int CountWithin(const Eigen::Vector3f& q, float radius_m, int stop_at) const;
    /// True when any point lies within radius_m of q.
    bool AnyWithin(const Eigen::Vector3f& q, float radius_m) const {
        return CountWithin(q, radius_m, 1) > 0;
    }
    Eigen::Vector3i CellOf(const Eigen::Vector3f& p) const {
        return (p * inv_cell_).array().floor().cast<int>();
    }

private:
    const Cloud& points_;
    float inv_cell_;
    std::vector<int> order_;  ///< point indices sorted by cell
    std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>> cells_;
};

}  // namespace dynobs
