#pragma once
/// The cost grid's rolling window (costmap_2d's `rolling_window`, Costmap2D::updateOrigin): the
/// window follows the robot by whole cells, so that cell contents move without resampling.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace dynobs {

/// CostGridConfig::rolling: fixed, always centred on the sensor, or fixed until the sensor's
/// raytrace range reaches past the fixed window's edge and centred from then on.
enum class RollingMode : std::uint8_t { kOff, kOn, kAuto };

/// "off", "on", "auto"; nullopt for anything else.
std::optional<RollingMode> ParseRollingMode(const std::string& text);

/// Moves a row-major width x height array by whole cells, in place and without allocating:
/// afterwards cell (ix, iy) holds what cell (ix + shift.x, iy + shift.y) held (the window's
/// origin moved by `shift` cells); cells with no such source get `fill`. O(width * height).
template <typename T>
void ShiftCells(std::vector<T>& cells, int width, int height, const Eigen::Vector2i& shift, T fill);

/// Whole cells by which a window with its lower-left corner at `origin` [m] must move so that
/// it is centred on `xy` [m] (`size_m` wide and high), truncated towards zero as
/// costmap_2d's updateOrigin: a move of less than one cell does not shift it.
Eigen::Vector2d CellsToCenter(const Eigen::Vector2d& origin, const Eigen::Vector2d& size_m,
                              double resolution_m, const Eigen::Vector2d& xy);

/// Whether a sensor at `xy` with range `range_m` (+inf: unlimited) reaches past the edge of the
/// window with its lower-left corner at `origin` [m], `size_m` wide and high.
bool ReachesPastEdge(const Eigen::Vector2d& origin, const Eigen::Vector2d& size_m,
                     const Eigen::Vector2d& xy, double range_m);

}  // namespace dynobs
