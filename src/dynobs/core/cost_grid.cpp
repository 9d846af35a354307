#include "dynobs/core/cost_grid.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "dynobs/core/config_error.hpp"

namespace dynobs {
namespace {

constexpr int kMaxCells = 20000;
/// Cells of a layer at most: 16 M cells (4000 x 4000) take about 180 MB with the per-cell
/// stamps and flags; more is no map a robot plans in, but a typo.
constexpr long long kMaxTotalCells = 16000000;
/// Cell sizes [m]: below a millimetre or above 10 m is no cost map.
constexpr double kMinResolution_m = 0.001;
constexpr double kMaxResolution_m = 10.0;
constexpr std::uint8_t kHitFlag = 1;
constexpr std::uint8_t kClearFlag = 2;

GridLayer MakeLayer(const CostGridConfig& c) {
    GridLayer layer;
    layer.width = c.width_cells;
    layer.height = c.height_cells;
    layer.resolution_m = c.resolution_m;
    layer.origin_x_m = c.origin_x_m;
    layer.origin_y_m = c.origin_y_m;
    layer.cost.assign(static_cast<size_t>(c.width_cells) * static_cast<size_t>(c.height_cells), 0);
    return layer;
}

/// Width and height of a layer [m].
Eigen::Vector2d SizeM(const GridLayer& layer) {
    return Eigen::Vector2d(layer.width, layer.height) * layer.resolution_m;
}

size_t Index(const GridLayer& layer, const Eigen::Vector2i& c) {
    return static_cast<size_t>(c.y()) * static_cast<size_t>(layer.width) +
           static_cast<size_t>(c.x());
}

/// Liang-Barsky: narrows [t0, t1] to where p + t d lies in [lo, hi] on one axis.
bool ClipAxis(double p, double d, double lo, double hi, double& t0, double& t1) {
    if (d == 0.0) return p >= lo && p < hi;  // half-open, like the cells
    double ta = (lo - p) / d, tb = (hi - p) / d;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    return t0 < t1;
}

/// Amanatides-Woo traversal in grid units (cell (i, j) covers [i, i+1) x [j, j+1)) of a + t d
/// for t in [0, 1] clipped to max_len and the grid; calls f(ix, iy) for each cell before the
/// one holding a + d.
template <typename F>
void TraverseRay(const GridLayer& layer, const Eigen::Vector2d& a, const Eigen::Vector2d& d,
                 double max_len, F&& f) {
    const double len = d.norm();
    if (!(len > 0.0)) return;
    const int ex = static_cast<int>(std::floor(std::clamp(a.x() + d.x(), -1.0, layer.width + 1.0)));
    const int ey =
        static_cast<int>(std::floor(std::clamp(a.y() + d.y(), -1.0, layer.height + 1.0)));
    double t0 = 0.0, t1 = std::min(1.0, max_len / len);
    if (!ClipAxis(a.x(), d.x(), 0.0, layer.width, t0, t1) ||
        !ClipAxis(a.y(), d.y(), 0.0, layer.height, t0, t1))
        return;
    int ix = std::clamp(static_cast<int>(std::floor(a.x() + t0 * d.x())), 0, layer.width - 1);
    int iy = std::clamp(static_cast<int>(std::floor(a.y() + t0 * d.y())), 0, layer.height - 1);
    const int sx = d.x() > 0.0 ? 1 : -1, sy = d.y() > 0.0 ? 1 : -1;
    const double inf = std::numeric_limits<double>::infinity();
    // tx, ty: parameter t at which the ray crosses the next cell border in x and in y.
    double tx = d.x() != 0.0 ? (ix + (sx > 0 ? 1 : 0) - a.x()) / d.x() : inf;
    double ty = d.y() != 0.0 ? (iy + (sy > 0 ? 1 : 0) - a.y()) / d.y() : inf;
    const double dtx = d.x() != 0.0 ? 1.0 / std::abs(d.x()) : inf;
    const double dty = d.y() != 0.0 ? 1.0 / std::abs(d.y()) : inf;
    const auto w = static_cast<unsigned>(layer.width), h = static_cast<unsigned>(layer.height);
    while (ix != ex || iy != ey) {
        if (static_cast<unsigned>(ix) < w && static_cast<unsigned>(iy) < h) f(ix, iy);
        if (tx <= ty) {
            if (tx >= t1) break;
            ix += sx;
            tx += dtx;
        } else {
            if (ty >= t1) break;
            iy += sy;
            ty += dty;
        }
    }
}

/// Dynamic cost of a cell centre offset d from the object (paper III-H: costs expanded along
/// the velocity). The disc of radius r at p + v t first covers it at the smaller root of
/// |d - v t|^2 = r^2; the cost falls linearly from lethal at t = 0 to kDynamicHorizonCost at
/// t = horizon_s. Cells never covered for t in [0, horizon_s] (e.g. behind the object) get 0.
std::uint8_t DynamicCost(const Eigen::Vector2d& d, const Eigen::Vector2d& v, double r,
                         double horizon_s) {
    const double dd = d.squaredNorm(), rr = r * r;
    if (dd <= rr) return kLethalCost;
    const double vv = v.squaredNorm();
    if (!(vv > 0.0) || !(horizon_s > 0.0)) return 0;
    const double dv = d.dot(v);
    const double disc = dv * dv - vv * (dd - rr);
    if (dv <= 0.0 || disc < 0.0) return 0;  // both roots negative, or the path misses it
    const double t = (dv - std::sqrt(disc)) / vv;
    if (t > horizon_s) return 0;
    const double span = static_cast<double>(kLethalCost - kDynamicHorizonCost);
    return static_cast<std::uint8_t>(std::lround(kLethalCost - span * t / horizon_s));
}

/// Uncertain cost of a cell last stamped age_s ago: 254 (1 - age / lifetime), 0 from lifetime on.
std::uint8_t UncertainCost(double age_s, double lifetime_s) {
    if (!(age_s < lifetime_s)) return 0;  // also never stamped (age = +inf)
    if (age_s <= 0.0) return kLethalCost;
    return static_cast<std::uint8_t>(std::lround(kLethalCost * (1.0 - age_s / lifetime_s)));
}

}  // namespace

std::string Validate(const CostGridConfig& c) {
    if (!(c.resolution_m >= kMinResolution_m && c.resolution_m <= kMaxResolution_m))
        return "resolution_m must be in [0.001, 10] metres";
    if (c.width_cells <= 0 || c.width_cells > kMaxCells) return "width_cells must be in [1, 20000]";
    if (c.height_cells <= 0 || c.height_cells > kMaxCells)
        return "height_cells must be in [1, 20000]";
    if (static_cast<long long>(c.width_cells) * c.height_cells > kMaxTotalCells)
        return "width_cells x height_cells must be at most 16000000 cells (4000 x 4000), got " +
               std::to_string(static_cast<long long>(c.width_cells) * c.height_cells);
    if (!std::isfinite(c.origin_x_m)) return "origin_x_m must be finite";
    if (!std::isfinite(c.origin_y_m)) return "origin_y_m must be finite";
    if (!(std::isfinite(c.dynamic_horizon_s) && c.dynamic_horizon_s >= 0.0))
        return "dynamic_horizon_s must be a non-negative number of seconds";
    if (!(std::isfinite(c.object_radius_m) && c.object_radius_m >= 0.0))
        return "object_radius_m must be a non-negative number of metres";
    if (!(std::isfinite(c.uncertain_lifetime_s) && c.uncertain_lifetime_s > 0.0))
        return "uncertain_lifetime_s must be a positive number of seconds";
    if (c.static_hit_increment < 1 || c.static_hit_increment > kLethalCost)
        return "static_hit_increment must be in [1, 254]";
    if (c.static_clear_decrement < 1 || c.static_clear_decrement > kLethalCost)
        return "static_clear_decrement must be in [1, 254]";
    if (!(c.max_raytrace_range_m > 0.0))  // +inf is allowed: no range limit
        return "max_raytrace_range_m must be a positive number of metres";
    if (!ParseRollingMode(c.rolling))
        return "rolling must be one of off, on, auto (got '" + c.rolling + "')";
    return {};
}

std::optional<Eigen::Vector2i> WorldToCell(const GridLayer& layer, double x, double y) {
    const double gx = std::floor((x - layer.origin_x_m) / layer.resolution_m);
    const double gy = std::floor((y - layer.origin_y_m) / layer.resolution_m);
    // Compare as doubles first: NaN and huge values never reach the int conversion.
    if (!(gx >= 0.0 && gy >= 0.0 && gx < layer.width && gy < layer.height)) return std::nullopt;
    return Eigen::Vector2i(static_cast<int>(gx), static_cast<int>(gy));
}

Eigen::Vector2d CellCenter(const GridLayer& layer, int ix, int iy) {
    return {layer.origin_x_m + (ix + 0.5) * layer.resolution_m,
            layer.origin_y_m + (iy + 0.5) * layer.resolution_m};
}

std::vector<Eigen::Vector2i> RaytraceCells(const GridLayer& layer, const Eigen::Vector2d& from,
                                           const Eigen::Vector2d& to, double max_range_m) {
    const Eigen::Vector2d origin(layer.origin_x_m, layer.origin_y_m);
    const double inv = 1.0 / layer.resolution_m;
    std::vector<Eigen::Vector2i> cells;
    TraverseRay(layer, (from - origin) * inv, (to - from) * inv, max_range_m * inv,
                [&](int ix, int iy) { cells.emplace_back(ix, iy); });
    return cells;
}

CostGrid::CostGrid(const CostGridConfig& config)
    : config_((ThrowIfInvalid("cost_grid", Validate(config)), config)),
      static_(MakeLayer(config)),
      dynamic_(MakeLayer(config)),
      mode_(*ParseRollingMode(config.rolling)),
      rolling_(mode_ == RollingMode::kOn) {
    uncertain_stamp_s_.assign(static_.cost.size(), -std::numeric_limits<double>::infinity());
    frame_flags_.assign(static_.cost.size(), 0);
    static_.observed.assign(static_.cost.size(), 0);
    dynamic_.observed = static_.observed;
}

void CostGrid::UpdateStatic(const Eigen::Vector3f& sensor_world, const Cloud& obstacle_points,
                            const Cloud& clearing_points) {
    const Eigen::Vector2d origin(static_.origin_x_m, static_.origin_y_m);
    const double inv = 1.0 / static_.resolution_m;
    const Eigen::Vector2d a = (sensor_world.head<2>().cast<double>() - origin) * inv;
    const double max_len = config_.max_raytrace_range_m * inv;
    auto flag = [&](size_t i, std::uint8_t bit) {
        if (frame_flags_[i] == 0) touched_.push_back(static_cast<int>(i));
        frame_flags_[i] |= bit;
    };
    auto clear_ray = [&](const Eigen::Vector3f& p) {
        const Eigen::Vector2d b = (p.head<2>().cast<double>() - origin) * inv;
        TraverseRay(static_, a, b - a, max_len, [&](int ix, int iy) {
            flag(static_cast<size_t>(iy) * static_cast<size_t>(static_.width) +
                     static_cast<size_t>(ix),
                 kClearFlag);
        });
    };
    for (const auto& p : clearing_points) {
        clear_ray(p);
        // The endpoint's cell is seen (the point lies in it) but not cleared by its own ray.
        if (const auto c = WorldToCell(static_, p.x(), p.y())) MarkObserved(Index(static_, *c));
    }
    for (const auto& p : obstacle_points) {
        clear_ray(p);
        if (const auto c = WorldToCell(static_, p.x(), p.y())) flag(Index(static_, *c), kHitFlag);
    }
    // Hits win over clearing within one call (costmap_2d marks after it clears).
    for (const int i : touched_) {
        const auto k = static_cast<size_t>(i);
        const int cost = static_.cost[k];
        const int updated = (frame_flags_[k] & kHitFlag)
                                ? std::min<int>(kLethalCost, cost + config_.static_hit_increment)
                                : std::max(0, cost - config_.static_clear_decrement);
        static_.cost[k] = static_cast<std::uint8_t>(updated);
        MarkObserved(k);
        frame_flags_[k] = 0;
    }
    touched_.clear();
}

void CostGrid::SetDynamic(const std::vector<DynamicObstacle>& obstacles) {
    std::fill(dynamic_.cost.begin(), dynamic_.cost.end(), std::uint8_t{0});
    const double res = dynamic_.resolution_m;
    const double horizon = config_.dynamic_horizon_s;
    for (const auto& o : obstacles) {
        if (!o.position.allFinite() || !o.velocity.allFinite() || !std::isfinite(o.radius_m))
            continue;
        // At least half a cell diagonal, so the cell holding the position is always lethal.
        const double r = std::max({o.radius_m, config_.object_radius_m, res * std::sqrt(0.5)});
        const Eigen::Vector2d end = o.position + o.velocity * horizon;
        const Eigen::Vector2d lo = o.position.cwiseMin(end).array() - r;
        const Eigen::Vector2d hi = o.position.cwiseMax(end).array() + r;
        auto to_cell = [&](double v, double origin, int n) {
            return static_cast<int>(std::clamp(std::floor((v - origin) / res), 0.0, n - 1.0));
        };
        const int x0 = to_cell(lo.x(), dynamic_.origin_x_m, dynamic_.width);
        const int x1 = to_cell(hi.x(), dynamic_.origin_x_m, dynamic_.width);
        const int y0 = to_cell(lo.y(), dynamic_.origin_y_m, dynamic_.height);
        const int y1 = to_cell(hi.y(), dynamic_.origin_y_m, dynamic_.height);
        for (int iy = y0; iy <= y1; ++iy)
            for (int ix = x0; ix <= x1; ++ix) {
                const std::uint8_t c =
                    DynamicCost(CellCenter(dynamic_, ix, iy) - o.position, o.velocity, r, horizon);
                std::uint8_t& cell = dynamic_.cost[Index(dynamic_, {ix, iy})];
                cell = std::max(cell, c);
            }
    }
}

void CostGrid::UpdateUncertain(double time_s, const Cloud& points) {
    for (const auto& p : points)
        if (const auto c = WorldToCell(static_, p.x(), p.y())) {
            const size_t i = Index(static_, *c);
            uncertain_stamp_s_[i] = std::max(uncertain_stamp_s_[i], time_s);
            MarkObserved(i);
        }
}

GridLayer CostGrid::uncertain_layer(double time_s) const {
    GridLayer layer = static_;  // its place (the window may have rolled) and mask
    for (size_t i = 0; i < layer.cost.size(); ++i)
        layer.cost[i] = UncertainCost(time_s - uncertain_stamp_s_[i], config_.uncertain_lifetime_s);
    return layer;
}

void CostGrid::Follow(const Eigen::Vector2d& sensor_xy) {
    if (!rolling_ && mode_ == RollingMode::kAuto)
        rolling_ = ReachesPastEdge({static_.origin_x_m, static_.origin_y_m}, SizeM(static_),
                                   sensor_xy, config_.max_raytrace_range_m);
    if (rolling_) CenterOn(sensor_xy);
}

void CostGrid::CenterOn(const Eigen::Vector2d& xy) {
    if (!xy.allFinite()) return;
    const int w = static_.width, h = static_.height;
    const double res = static_.resolution_m;
    const Eigen::Vector2d move =
        CellsToCenter({static_.origin_x_m, static_.origin_y_m}, SizeM(static_), res, xy);
    if (move.isZero()) return;
    // A move of a whole window or more empties it: the shift of the cells stops there.
    const Eigen::Vector2i shift(static_cast<int>(std::clamp(move.x(), -1.0 * w, 1.0 * w)),
                                static_cast<int>(std::clamp(move.y(), -1.0 * h, 1.0 * h)));
    moved_cells_ += move;
    for (GridLayer* layer : {&static_, &dynamic_}) {
        ShiftCells(layer->cost, w, h, shift, std::uint8_t{0});
        ShiftCells(layer->observed, w, h, shift, std::uint8_t{0});
        layer->origin_x_m = config_.origin_x_m + moved_cells_.x() * res;
        layer->origin_y_m = config_.origin_y_m + moved_cells_.y() * res;
    }
    ShiftCells(uncertain_stamp_s_, w, h, shift, -std::numeric_limits<double>::infinity());
}

GridLayer CostGrid::Aggregate(double time_s) const {
    GridLayer layer = static_;
    for (size_t i = 0; i < layer.cost.size(); ++i)
        layer.cost[i] =
            std::max({layer.cost[i], dynamic_.cost[i],
                      UncertainCost(time_s - uncertain_stamp_s_[i], config_.uncertain_lifetime_s)});
    return layer;
}

}  // namespace dynobs
