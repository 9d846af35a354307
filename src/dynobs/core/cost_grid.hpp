#pragma once
/// Three-layer 2-D cost grid (paper Section III-H): static (raytraced clearing), dynamic (costs
/// expanded along the velocity), uncertain (short-lived), and their aggregate for planning.
#include <cstdint>
#include <string>
#include <vector>

#include "dynobs/core/types.hpp"

namespace dynobs {

struct CostGridConfig {
    double resolution_m{0.05};    ///< cell size [m]
    int width_cells{400};         ///< cells along world x
    int height_cells{400};        ///< cells along world y
    double origin_x_m{-10.0};     ///< world x of the lower-left corner of cell (0, 0) [m]
    double origin_y_m{-10.0};     ///< world y of that corner [m]
    double dynamic_horizon_s{1.5};  ///< dynamic costs are expanded over this prediction time [s]
    double object_radius_m{0.3};  ///< footprint radius added around each dynamic object [m]
    double uncertain_lifetime_s{1.0};  ///< uncertain costs decay to zero over this time [s]
    int static_hit_increment{60};  ///< cost added to a static cell per hit (max 254)
    int static_clear_decrement{40};  ///< cost removed from a cell a ray passes through
    double max_raytrace_range_m{5.0};  ///< rays are cleared up to this range [m]
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const CostGridConfig& config);

inline constexpr std::uint8_t kLethalCost = 254;

/// One layer; cell (ix, iy) covers [origin + ix*res, origin + (ix+1)*res) in x, likewise y.
struct GridLayer {
    int width{0}, height{0};
    double resolution_m{0.05};
    double origin_x_m{0.0}, origin_y_m{0.0};
    std::vector<std::uint8_t> cost;  ///< row-major, iy * width + ix; 0 free .. 254 lethal
};

struct DynamicObstacle {
    Eigen::Vector2d position{Eigen::Vector2d::Zero()};  ///< world x-y [m]
    Eigen::Vector2d velocity{Eigen::Vector2d::Zero()};  ///< [m/s]
    double radius_m{0.3};  ///< half the larger horizontal extent of the cluster [m]
};

class CostGrid {
public:
    explicit CostGrid(const CostGridConfig& config);
    /// Static layer: clears the cells on the rays from the sensor to each clearing endpoint
    /// (any observed point, ground included) and to each obstacle, then adds hits at obstacles.
    void UpdateStatic(const Eigen::Vector3f& sensor_world, const Cloud& obstacle_points,
                      const Cloud& clearing_points);
    /// Dynamic layer, rebuilt each frame: lethal footprint at each object, and costs decaying
    /// linearly along position + velocity * t for t in [0, dynamic_horizon_s].
    void SetDynamic(const std::vector<DynamicObstacle>& obstacles);
    /// Uncertain layer: stamps the points at time_s; costs fade over uncertain_lifetime_s.
    void UpdateUncertain(double time_s, const Cloud& points);
    /// The cell-wise maximum of the three layers at time_s.
    GridLayer Aggregate(double time_s) const;

    const GridLayer& static_layer() const { return static_; }
    const GridLayer& dynamic_layer() const { return dynamic_; }
    /// The uncertain layer as costs at time_s.
    GridLayer uncertain_layer(double time_s) const;

private:
    CostGridConfig config_;
    GridLayer static_, dynamic_;
    std::vector<double> uncertain_stamp_s_;  ///< last time each cell was seen uncertain
};

/// Cell (ix, iy) of a world point, or nullopt when outside the grid.
std::optional<Eigen::Vector2i> WorldToCell(const GridLayer& layer, double x, double y);

}  // namespace dynobs
