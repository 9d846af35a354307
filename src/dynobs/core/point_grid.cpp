#include "dynobs/core/point_grid.hpp"

#include <algorithm>
#include <numeric>

namespace dynobs {

std::uint64_t PackCell(int x, int y, int z) {
    constexpr std::uint64_t kMask = (1u << 21) - 1;
    const auto u = [](int v) { return static_cast<std::uint64_t>(v + (1 << 20)) & kMask; };
    return (u(x) << 42) | (u(y) << 21) | u(z);
}

PointGrid::PointGrid(const Cloud& points, float cell_size_m)
    : points_(points), inv_cell_(1.f / cell_size_m) {
    std::vector<std::uint64_t> keys(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        const Eigen::Vector3i c = CellOf(points[i]);
        keys[i] = PackCell(c.x(), c.y(), c.z());
    }
    order_.resize(points.size());
    std::iota(order_.begin(), order_.end(), 0);
    std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) {
        return keys[static_cast<size_t>(a)] < keys[static_cast<size_t>(b)];
    });
    cells_.reserve(points.size() / 4 + 1);
    for (std::uint32_t k = 0; k < order_.size();) {
        const std::uint64_t key = keys[static_cast<size_t>(order_[k])];
        std::uint32_t end = k + 1;
        while (end < order_.size() && keys[static_cast<size_t>(order_[end])] == key) ++end;
        cells_.emplace(key, std::make_pair(k, end));
        k = end;
    }
}

int PointGrid::CountWithin(const Eigen::Vector3f& q, float radius_m, int stop_at) const {
    int count = 0;
    VisitWithin(q, radius_m, [&](int) { return ++count < stop_at; });
    return count;
}

}  // namespace dynobs
