#include "dynobs/core/filters.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "dynobs/core/point_grid.hpp"

namespace dynobs {
namespace {

bool PositiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

/// Voxel cell of one finite input point.
struct VoxelEntry {
    Eigen::Vector3i cell;
    std::uint32_t index;
};

/// (voxel key, point index): equal keys are one voxel, and sorted keys follow the voxel order.
using KeyedIndex = std::pair<std::uint64_t, std::uint32_t>;

/// Cells floor(p * (1 / leaf)) of the finite points, computed in float exactly as pcl::VoxelGrid
/// (and PointGrid::CellOf) does. Non-finite points are skipped, as in pcl::VoxelGrid.
std::vector<VoxelEntry> VoxelEntries(const Cloud& points, double leaf_m) {
    const float inv_leaf = 1.f / static_cast<float>(leaf_m);
    std::vector<VoxelEntry> entries;
    entries.reserve(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        if (!points[i].allFinite()) continue;
        const Eigen::Vector3i cell = (points[i] * inv_leaf).array().floor().cast<int>();
        entries.push_back({cell, static_cast<std::uint32_t>(i)});
    }
    return entries;
}

/// Order of pcl::VoxelGrid, whose index (ijk - min_b) . divb_mul has x fastest, then y, then z.
bool VoxelLess(const VoxelEntry& a, const VoxelEntry& b) {
    if (a.cell.z() != b.cell.z()) return a.cell.z() < b.cell.z();
    if (a.cell.y() != b.cell.y()) return a.cell.y() < b.cell.y();
    if (a.cell.x() != b.cell.x()) return a.cell.x() < b.cell.x();
    return a.index < b.index;
}

/// Stable LSD radix sort of (key, index) pairs by key, kDigitBits a pass, over the bits that
/// max_key needs: O(n) a pass where std::sort's comparisons were the filter's largest cost.
void RadixSortByKey(std::vector<KeyedIndex>& keys, std::uint64_t max_key) {
    constexpr int kDigitBits = 11;
    constexpr std::uint64_t kDigitMask = (std::uint64_t{1} << kDigitBits) - 1;
    std::vector<KeyedIndex> buffer(keys.size());
    std::vector<std::uint32_t> start(size_t{1} << kDigitBits);
    for (int shift = 0; shift < 64 && (max_key >> shift) != 0; shift += kDigitBits) {
        std::fill(start.begin(), start.end(), 0u);
        for (const auto& k : keys) ++start[(k.first >> shift) & kDigitMask];
        std::uint32_t sum = 0;
        for (auto& s : start) sum += std::exchange(s, sum);  // exclusive prefix sum
        for (const auto& k : keys) buffer[start[(k.first >> shift) & kDigitMask]++] = k;
        keys.swap(buffer);
    }
}

/// Sorted (key, index) pairs. When every axis spans fewer than 2^21 cells (100 km at 5 cm)
/// the cell relative to the minimum cell has a 64-bit linear index (z slowest, x fastest) over
/// the bounding box of the cells, which sorts by radix; otherwise the cells are sorted directly
/// and the key is the voxel's rank. Ties keep input order, so each centroid is summed in input
/// order.
std::vector<KeyedIndex> SortedVoxelKeys(const std::vector<VoxelEntry>& entries) {
    std::vector<KeyedIndex> keys(entries.size());
    if (entries.empty()) return keys;
    Eigen::Vector3i lo = entries[0].cell, hi = entries[0].cell;
    for (const auto& e : entries) {
        lo = lo.cwiseMin(e.cell);
        hi = hi.cwiseMax(e.cell);
    }
    constexpr std::int64_t kAxisCells = std::int64_t{1} << 21;
    const Eigen::Matrix<std::int64_t, 3, 1> span =
        hi.cast<std::int64_t>() - lo.cast<std::int64_t>();
    if (span.maxCoeff() < kAxisCells) {
        const auto u = [](int v) { return static_cast<std::uint64_t>(v); };
        const std::uint64_t nx = u(span.x() + 1), ny = u(span.y() + 1);
        for (size_t i = 0; i < entries.size(); ++i) {
            const Eigen::Vector3i c = entries[i].cell - lo;
            keys[i] = {(u(c.z()) * ny + u(c.y())) * nx + u(c.x()), entries[i].index};
        }
        RadixSortByKey(keys, (u(span.z()) * ny + u(span.y())) * nx + u(span.x()));
        return keys;
    }
    std::vector<VoxelEntry> sorted = entries;
    std::sort(sorted.begin(), sorted.end(), VoxelLess);
    std::uint64_t rank = 0;
    for (size_t i = 0; i < sorted.size(); ++i) {
        if (i > 0 && sorted[i].cell != sorted[i - 1].cell) ++rank;
        keys[i] = {rank, sorted[i].index};
    }
    return keys;
}

/// l_d: a camera-frame point with 0 < z <= max_z.
struct DepthRange {
    float max_z;
    bool operator()(const Eigen::Vector3f& p) const { return p.z() > 0.f && p.z() <= max_z; }
};

/// l_g and l_h: a world-frame point with min_z < z <= max_z.
struct HeightRange {
    float min_z, max_z;
    bool operator()(const Eigen::Vector3f& p) const { return p.z() > min_z && p.z() <= max_z; }
};

}  // namespace

std::string Validate(const FilterConfig& config) {
    if (!PositiveFinite(config.max_depth_m)) return "max_depth_m must be positive and finite";
    if (!std::isfinite(config.min_height_m)) return "min_height_m must be finite";
    if (!std::isfinite(config.max_height_m)) return "max_height_m must be finite";
    if (!(config.min_height_m < config.max_height_m))
        return "min_height_m must be below max_height_m";
    if (!PositiveFinite(config.voxel_size_m)) return "voxel_size_m must be positive and finite";
    if (config.min_neighbors < 0) return "min_neighbors must be >= 0";
    if (!PositiveFinite(config.radius_m)) return "radius_m must be positive and finite";
    return "";
}

Cloud CropDepth(const Cloud& points_camera, double max_depth_m) {
    const DepthRange in_range{static_cast<float>(max_depth_m)};
    Cloud out;
    out.reserve(points_camera.size());
    for (const auto& p : points_camera)
        if (in_range(p)) out.push_back(p);
    return out;
}

Cloud CropHeight(const Cloud& points_world, double min_height_m, double max_height_m) {
    const HeightRange in_range{static_cast<float>(min_height_m), static_cast<float>(max_height_m)};
    Cloud out;
    out.reserve(points_world.size());
    for (const auto& p : points_world)
        if (in_range(p)) out.push_back(p);
    return out;
}

Cloud VoxelFilter(const Cloud& points, double leaf_m) {
    const std::vector<KeyedIndex> keys = SortedVoxelKeys(VoxelEntries(points, leaf_m));
    Cloud out;
    for (size_t k = 0; k < keys.size();) {
        // Sum in double so large voxels do not lose precision; the mean is the PCL centroid.
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        size_t end = k;
        for (; end < keys.size() && keys[end].first == keys[k].first; ++end)
            sum += points[keys[end].second].cast<double>();
        out.push_back((sum / static_cast<double>(end - k)).cast<float>());
        k = end;
    }
    return out;
}

Cloud RadiusOutlierRemoval(const Cloud& points, double radius_m, int min_neighbors) {
    if (min_neighbors <= 0) return points;  // every point has >= 0 other neighbours
    const float radius = static_cast<float>(radius_m);
    const PointGrid grid(points, radius);
    // CountWithin includes the query point itself, so "min_neighbors others" is
    // "min_neighbors + 1 in total"; counting stops there.
    const int needed = min_neighbors + 1;
    Cloud out;
    out.reserve(points.size());
    for (const auto& p : points)
        if (grid.CountWithin(p, radius, needed) >= needed) out.push_back(p);
    return out;
}

FilteredClouds FilterCloud(const Cloud& points_camera, const Eigen::Isometry3f& T_world_camera,
                           const FilterConfig& config) {
    // CropDepth, the transform (inline: the same as TransformCloud) and CropHeight in one pass,
    // counted first: h^d is kept for the vote, so it is allocated once at its size, with no
    // intermediate cloud (a fresh megabyte-sized block is faulted in at every frame).
    const DepthRange in_depth{static_cast<float>(config.max_depth_m)};
    const HeightRange in_height{static_cast<float>(config.min_height_m),
                                static_cast<float>(config.max_height_m)};
    size_t kept = 0;
    for (const auto& p : points_camera) kept += in_depth(p) && in_height(T_world_camera * p);
    FilteredClouds result;
    result.dense.reserve(kept);
    for (const auto& p : points_camera) {
        if (!in_depth(p)) continue;
        const Eigen::Vector3f world = T_world_camera * p;
        if (in_height(world)) result.dense.push_back(world);
    }
    result.filtered = RadiusOutlierRemoval(VoxelFilter(result.dense, config.voxel_size_m),
                                           config.radius_m, config.min_neighbors);
    return result;
}

}  // namespace dynobs
