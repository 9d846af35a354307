#include "dynobs/core/point_grid.hpp"

#include <algorithm>
#include <numeric>

namespace dynobs {

std::uint64_t PackCell(int x, int y, int z) {
    constexpr std::uint64_t kMask = (1u << 21) - 1;
    const auto u = [](int v) { return static_cast<std::uint64_t>(v + (1 << 20)) & kMask; };
    return (u(x) << 42) | (u(y) << 21) | u(z);
}

PointGrid::PointGrid(const Cloud& points, float cell_size_m) : inv_cell_(1.f / cell_size_m) {
    std::vector<Eigen::Vector3i> cells(points.size());
    for (size_t i = 0; i < points.size(); ++i) cells[i] = CellOf(points[i]);
    if (points.empty()) return;
    Eigen::Vector3i lo = cells[0], hi = cells[0];
    for (const auto& c : cells) {
        lo = lo.cwiseMin(c);
        hi = hi.cwiseMax(c);
    }
    // In 64 bits: the span of cells far apart does not fit an int.
    const Eigen::Matrix<std::int64_t, 3, 1> dims =
        (hi.cast<std::int64_t>() - lo.cast<std::int64_t>()).array() + 1;
    const auto n = static_cast<std::int64_t>(points.size());
    // Each factor is checked before the product so that it cannot overflow.
    const std::int64_t max_cells = kDenseCellsPerPoint * n + kDenseMinCells;
    if (dims.maxCoeff() <= max_cells && dims.x() * dims.y() <= max_cells &&
        dims.x() * dims.y() * dims.z() <= max_cells) {
        lo_ = lo;
        dims_ = dims.cast<int>();
        BuildDense(cells, points);
    } else {
        BuildHash(cells, points);
    }
}

/// Counting sort by linear cell index: O(n + cells) and stable, so each cell keeps input order.
void PointGrid::BuildDense(const std::vector<Eigen::Vector3i>& cells, const Cloud& points) {
    std::vector<std::uint32_t> cell_of(cells.size());
    const size_t num_cells = RowStart(0, static_cast<size_t>(dims_.z()));  // row "one past z"
    cell_start_.assign(num_cells + 1, 0);
    for (size_t i = 0; i < cells.size(); ++i) {
        const Eigen::Vector3i r = cells[i] - lo_;
        cell_of[i] = static_cast<std::uint32_t>(
            RowStart(static_cast<size_t>(r.y()), static_cast<size_t>(r.z())) +
            static_cast<size_t>(r.x()));
        ++cell_start_[cell_of[i] + 1];
    }
    std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
    std::vector<std::uint32_t> next(cell_start_.begin(), cell_start_.end() - 1);
    sorted_points_.resize(points.size());
    sorted_index_.resize(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        const std::uint32_t k = next[cell_of[i]]++;
        sorted_points_[k] = points[i];
        sorted_index_[k] = static_cast<int>(i);
    }
}

void PointGrid::BuildHash(const std::vector<Eigen::Vector3i>& cells, const Cloud& points) {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(cells.size());
    for (size_t i = 0; i < cells.size(); ++i)
        keyed[i] = {PackCell(cells[i].x(), cells[i].y(), cells[i].z()),
                    static_cast<std::uint32_t>(i)};
    std::sort(keyed.begin(), keyed.end());  // by key, then input order
    sorted_points_.resize(points.size());
    sorted_index_.resize(points.size());
    for (size_t k = 0; k < keyed.size(); ++k) {
        sorted_points_[k] = points[keyed[k].second];
        sorted_index_[k] = static_cast<int>(keyed[k].second);
    }
    cells_.reserve(points.size() / 4 + 1);
    for (std::uint32_t k = 0; k < keyed.size();) {
        std::uint32_t end = k + 1;
        while (end < keyed.size() && keyed[end].first == keyed[k].first) ++end;
        cells_.emplace(keyed[k].first, Run(k, end));
        k = end;
    }
}

PointGrid::Run PointGrid::DenseRow(int x, int y, int z, int reach) const {
    const std::int64_t ry = std::int64_t{y} - lo_.y(), rz = std::int64_t{z} - lo_.z();
    if (ry < 0 || ry >= dims_.y() || rz < 0 || rz >= dims_.z()) return {0, 0};
    const std::int64_t x0 = std::max<std::int64_t>(std::int64_t{x} - reach - lo_.x(), 0);
    const std::int64_t x1 =
        std::min<std::int64_t>(std::int64_t{x} + reach - lo_.x(), dims_.x() - 1);
    if (x0 > x1) return {0, 0};
    const size_t row = RowStart(static_cast<size_t>(ry), static_cast<size_t>(rz));
    return {cell_start_[row + static_cast<size_t>(x0)],
            cell_start_[row + static_cast<size_t>(x1) + 1]};
}

PointGrid::Run PointGrid::HashCell(int x, int y, int z) const {
    const auto it = cells_.find(PackCell(x, y, z));
    return it == cells_.end() ? Run(0, 0) : it->second;
}

void PointGrid::CollectWithin(const Eigen::Vector3f& q, float radius_m,
                              std::vector<int>& out) const {
    const float r2 = radius_m * radius_m;
    VisitRunsOf(q, radius_m, /*near_first=*/false, [&](Run run) {
        size_t n = out.size();
        out.resize(n + (run.second - run.first));
        for (std::uint32_t k = run.first; k < run.second; ++k) {
            out[n] = sorted_index_[k];
            n += (sorted_points_[k] - q).squaredNorm() <= r2;
        }
        out.resize(n);
        return true;
    });
}

template <typename Within>
int PointGrid::CountNearFirst(const Eigen::Vector3f& q, float radius_m, int limit,
                              Within within) const {
    // Branch-free over blocks of candidates (whether one is within is close to a coin toss),
    // with the stop test after each block; the count stops at limit as a point-by-point visit.
    constexpr std::uint32_t kBlock = 16;
    int count = 0;
    VisitRunsOf(q, radius_m, /*near_first=*/true, [&](Run run) {
        for (std::uint32_t k = run.first; k < run.second;) {
            const std::uint32_t end = std::min(k + kBlock, run.second);
            for (; k < end; ++k) count += within((sorted_points_[k] - q).squaredNorm());
            if (count >= limit) return false;
        }
        return true;
    });
    return std::min(count, limit);
}

int PointGrid::CountWithin(const Eigen::Vector3f& q, float radius_m, int stop_at) const {
    const float r2 = radius_m * radius_m;
    // A stop_at below 1 stops at the first point, as VisitWithin with ++count < stop_at did.
    return CountNearFirst(q, radius_m, std::max(stop_at, 1), [r2](float d2) { return d2 <= r2; });
}

bool PointGrid::AnyCloserThan(const Eigen::Vector3f& q, float radius_m) const {
    const float r2 = radius_m * radius_m;
    return CountNearFirst(q, radius_m, 1, [r2](float d2) { return d2 < r2; }) > 0;
}

}  // namespace dynobs
