#pragma once
/// A grid over a point cloud for fixed-radius neighbour queries: the one neighbourhood
/// structure of the core (radius filter, DBSCAN, voting search, box splitting). A query of
/// radius r visits the (2 ceil(r / cell) + 1)^3 cells around the query point.
///
/// The points are copied in cell order (z, then y, then x slowest to fastest; input order within
/// a cell), so the 2 ceil(r / cell) + 1 cells of one row along x are one contiguous run. When
/// the bounding box of the occupied cells is small (see PointGrid::kDenseCellsPerPoint) a dense
/// array of cell starts finds a row's run in two loads; otherwise a hash map finds each cell.
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "dynobs/core/types.hpp"

namespace dynobs {

/// Integer cell coordinates packed into one key (21 bits per axis, +-1e6 cells).
std::uint64_t PackCell(int x, int y, int z);

class PointGrid {
public:
    /// Dense cell starts are used while the cells of the bounding box number at most
    /// kDenseCellsPerPoint per point plus kDenseMinCells (4 bytes each); else the hash map.
    static constexpr std::int64_t kDenseCellsPerPoint = 8;
    static constexpr std::int64_t kDenseMinCells = std::int64_t{1} << 16;

    /// Indexes a copy of `points` with cells of cell_size_m; indices refer to `points`.
    PointGrid(const Cloud& points, float cell_size_m);

    /// Calls f(index) for every point within radius_m of q (inclusive) until f returns false.
    /// Returns false when f stopped the visit. The order is that of the cells with dz outermost
    /// and dx innermost, each cell's points in input order, on either storage.
    template <typename F>
    bool VisitWithin(const Eigen::Vector3f& q, float radius_m, F&& f) const {
        const float r2 = radius_m * radius_m;
        return VisitRunsOf(q, radius_m, /*near_first=*/false, [&](Run run) {
            for (std::uint32_t k = run.first; k < run.second; ++k)
                if ((sorted_points_[k] - q).squaredNorm() <= r2 && !f(sorted_index_[k]))
                    return false;
            return true;
        });
    }
    /// Appends to `out` the indices VisitWithin would visit, in the same order. Branch-free per
    /// point (whether a candidate is within the radius is close to a coin toss).
    void CollectWithin(const Eigen::Vector3f& q, float radius_m, std::vector<int>& out) const;
    /// Number of points within radius_m of q, counting at most up to stop_at.
    int CountWithin(const Eigen::Vector3f& q, float radius_m, int stop_at) const;
    /// True when any point lies within radius_m of q.
    bool AnyWithin(const Eigen::Vector3f& q, float radius_m) const {
        return CountWithin(q, radius_m, 1) > 0;
    }
    /// True when any point lies strictly closer to q than radius_m.
    bool AnyCloserThan(const Eigen::Vector3f& q, float radius_m) const;
    Eigen::Vector3i CellOf(const Eigen::Vector3f& p) const {
        return (p * inv_cell_).array().floor().cast<int>();
    }
    /// True when the cells are a dense array over their bounding box (false: a hash map).
    bool dense() const { return !cell_start_.empty(); }

private:
    /// Positions [begin, end) in sorted_points_.
    using Run = std::pair<std::uint32_t, std::uint32_t>;

    /// Cells on each side of the query cell that a query of radius_m must look at.
    int Reach(float radius_m) const {
        // The epsilon keeps a radius equal to the cell size (up to rounding) at one ring of cells.
        return static_cast<int>(std::ceil(radius_m * inv_cell_ - 1e-4f));
    }
    /// The k-th of the offsets -reach .. reach: in increasing order, or 0, -1, 1, -2, 2, ...
    static int RowOffset(int k, int reach, bool near_first) {
        return near_first ? ((k & 1) != 0 ? -(k + 1) / 2 : k / 2) : k - reach;
    }

    /// Calls g(run) for the runs of candidate points around q, row by row (dz outer, dy inner,
    /// near_first: see RowOffset), each row's cells along x in increasing order, until g
    /// returns false. Returns false when g stopped the visit.
    template <typename G>
    bool VisitRunsOf(const Eigen::Vector3f& q, float radius_m, bool near_first, G&& g) const {
        const int reach = Reach(radius_m);
        const Eigen::Vector3i c = CellOf(q);
        for (int kz = 0; kz <= 2 * reach; ++kz)
            for (int ky = 0; ky <= 2 * reach; ++ky) {
                const int y = c.y() + RowOffset(ky, reach, near_first);
                const int z = c.z() + RowOffset(kz, reach, near_first);
                if (dense()) {
                    if (!g(DenseRow(c.x(), y, z, reach))) return false;
                    continue;
                }
                for (int dx = -reach; dx <= reach; ++dx)
                    if (!g(HashCell(c.x() + dx, y, z))) return false;
            }
        return true;
    }
    /// Points around q for which within(d^2) holds, visiting the rows near q first and
    /// stopping at limit.
    template <typename Within>
    int CountNearFirst(const Eigen::Vector3f& q, float radius_m, int limit, Within within) const;
    /// Linear index of the first cell of row (ry, rz) of the box (coordinates from lo_).
    size_t RowStart(size_t ry, size_t rz) const {
        return static_cast<size_t>(dims_.x()) * (ry + static_cast<size_t>(dims_.y()) * rz);
    }
    /// Cells x - reach .. x + reach of row (y, z), clipped to the box; empty outside it.
    Run DenseRow(int x, int y, int z, int reach) const;
    Run HashCell(int x, int y, int z) const;

    void BuildDense(const std::vector<Eigen::Vector3i>& cells, const Cloud& points);
    void BuildHash(const std::vector<Eigen::Vector3i>& cells, const Cloud& points);

    float inv_cell_;
    Cloud sorted_points_;            ///< the points in cell order
    std::vector<int> sorted_index_;  ///< input index of each of sorted_points_
    // Dense storage: cell (x, y, z) of the box is lo_ + (x, y, z), linear index x + dims_.x() *
    // (y + dims_.y() z); its run is cell_start_[i] .. cell_start_[i + 1].
    Eigen::Vector3i lo_{0, 0, 0}, dims_{0, 0, 0};
    std::vector<std::uint32_t> cell_start_;
    // Hash storage, by PackCell key.
    std::unordered_map<std::uint64_t, Run> cells_;
};

}  // namespace dynobs
