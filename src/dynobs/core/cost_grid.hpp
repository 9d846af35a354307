#pragma once
/// Three-layer 2-D cost grid (paper Section III-H): static (raytraced clearing), dynamic (costs
/// expanded along the velocity), uncertain (short-lived), and their aggregate for planning.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dynobs/core/rolling_window.hpp"
#include "dynobs/core/types.hpp"

namespace dynobs {

struct CostGridConfig {
    double resolution_m{0.05};  ///< cell size [m]
    int width_cells{400};       ///< cells along world x [cells]
    int height_cells{400};      ///< cells along world y [cells]
    /// World x of the lower-left corner of cell (0, 0); a rolling window starts there and
    /// moves it by whole cells [m].
    double origin_x_m{-10.0};
    double origin_y_m{-10.0};       ///< world y of that corner [m]
    double dynamic_horizon_s{1.5};  ///< dynamic costs are expanded over this prediction time [s]
    /// Smallest footprint radius of a dynamic object: its disc has radius
    /// max(DynamicObstacle::radius_m, object_radius_m) [m].
    double object_radius_m{0.3};
    double uncertain_lifetime_s{1.0};  ///< uncertain costs decay to zero over this time [s]
    /// Cost added to a static cell in a frame with one or more hits in it (once per frame, not
    /// per hit; the cost saturates at 254) [cost].
    int static_hit_increment{60};
    int static_clear_decrement{40};    ///< cost removed per frame from a cell a ray crosses [cost]
    double max_raytrace_range_m{5.0};  ///< rays are cleared up to this range [m]
    /// costmap_2d's rolling window: "off" (fixed at origin_x_m, origin_y_m), "on" (centred on
    /// the sensor every frame, moved by whole cells), "auto" (fixed until the sensor's
    /// max_raytrace_range_m reaches past the fixed grid's edge, rolling from then on).
    std::string rolling{"auto"};
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const CostGridConfig& config);

inline constexpr std::uint8_t kLethalCost = 254;
/// Cost of the dynamic layer at the end of the prediction horizon (linear from kLethalCost).
inline constexpr std::uint8_t kDynamicHorizonCost = 50;

/// One layer; cell (ix, iy) covers [origin + ix*res, origin + (ix+1)*res) in x, likewise y.
struct GridLayer {
    int width{0}, height{0};
    double resolution_m{0.05};
    double origin_x_m{0.0}, origin_y_m{0.0};
    std::vector<std::uint8_t> cost;  ///< row-major, iy * width + ix; 0 free .. 254 lethal
    /// Per cell as `cost`: 1 once a ray, a hit or a point has reached it, 0 while never observed
    /// (unknown space, not free). Empty: every cell counts as observed (a layer built by hand).
    std::vector<std::uint8_t> observed;
};

/// True unless `layer` says cell i was never observed.
inline bool IsObserved(const GridLayer& layer, size_t i) {
    return layer.observed.empty() || layer.observed[i] != 0;
}

struct DynamicObstacle {
    Eigen::Vector2d position{Eigen::Vector2d::Zero()};  ///< world x-y [m]
    Eigen::Vector2d velocity{Eigen::Vector2d::Zero()};  ///< [m/s]
    double radius_m{0.3};  ///< half the larger horizontal extent of the cluster [m]
};

class CostGrid {
public:
    /// The config must be valid (see Validate).
    explicit CostGrid(const CostGridConfig& config);
    /// Static layer: clears the cells on the rays from the sensor to each clearing endpoint
    /// (any observed point, ground included) and to each obstacle, then adds hits at obstacles.
    /// Per call a cell is decremented at most once and incremented at most once; a cell with a
    /// hit in this call is not decremented in it (as costmap_2d marks after clearing). Every cell
    /// a ray crosses, a hit or a clearing endpoint lies in becomes observed.
    void UpdateStatic(const Eigen::Vector3f& sensor_world, const Cloud& obstacle_points,
                      const Cloud& clearing_points);
    /// Dynamic layer, rebuilt each frame: lethal footprint at each object, and costs decaying
    /// linearly along position + velocity * t for t in [0, dynamic_horizon_s].
    void SetDynamic(const std::vector<DynamicObstacle>& obstacles);
    /// Uncertain layer: stamps the points at time_s (their cells become observed); costs fade
    /// over uncertain_lifetime_s.
    void UpdateUncertain(double time_s, const Cloud& points);
    /// The cell-wise maximum of the three layers at time_s. Every layer returned carries the
    /// grid's one `observed` mask: what the sensor has seen is the same for all layers.
    GridLayer Aggregate(double time_s) const;

    const GridLayer& static_layer() const { return static_; }
    const GridLayer& dynamic_layer() const { return dynamic_; }
    /// The uncertain layer as costs at time_s.
    GridLayer uncertain_layer(double time_s) const;

    /// Per config.rolling, before a frame's updates: moves the window onto the sensor's world
    /// x-y (CenterOn) once it rolls; "auto" starts rolling when the sensor's raytrace range
    /// first reaches past the window's edge.
    void Follow(const Eigen::Vector2d& sensor_xy);
    /// costmap_2d's updateOrigin: moves the window by whole cells towards being centred on xy
    /// (a move under one cell does nothing). Every layer, mask and stamp moves with it; cells
    /// that leave are dropped, cells that enter are unknown (never observed, cost 0).
    void CenterOn(const Eigen::Vector2d& xy);
    /// Whether the window follows the sensor (rolling "on", or "auto" once it started).
    bool rolling() const { return rolling_; }

private:
    /// Marks cell i observed in the static and dynamic layers (the others copy the mask).
    void MarkObserved(size_t i) { static_.observed[i] = dynamic_.observed[i] = 1; }

    CostGridConfig config_;
    GridLayer static_, dynamic_;
    std::vector<double> uncertain_stamp_s_;  ///< last time each cell was seen uncertain
    std::vector<std::uint8_t> frame_flags_;  ///< per-call hit/clear flags, all 0 between calls
    std::vector<int> touched_;               ///< cells with a non-zero flag in this call
    RollingMode mode_{RollingMode::kAuto};
    bool rolling_{false};
    /// Whole cells the window has moved from the configured origin, as integral doubles.
    Eigen::Vector2d moved_cells_{Eigen::Vector2d::Zero()};
};

/// Cell (ix, iy) of a world point, or nullopt when outside the grid.
std::optional<Eigen::Vector2i> WorldToCell(const GridLayer& layer, double x, double y);
/// World x-y of the centre of cell (ix, iy) [m].
Eigen::Vector2d CellCenter(const GridLayer& layer, int ix, int iy);
/// Cells crossed by the segment from `from` to `to` (world x-y [m]) in traversal order
/// (Amanatides-Woo), clipped to max_range_m from `from` and to the grid, without the cell that
/// holds `to`: the free cells of a ray ending at an obstacle.
std::vector<Eigen::Vector2i> RaytraceCells(const GridLayer& layer, const Eigen::Vector2d& from,
                                           const Eigen::Vector2d& to, double max_range_m);

}  // namespace dynobs
