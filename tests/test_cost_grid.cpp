#include "dynobs/core/cost_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>

#include "dynobs/core/config_error.hpp"
#include "test_utils.hpp"

namespace dynobs {
namespace {

/// A 10 m x 6 m grid of 0.1 m cells with its lower-left corner at (-1, -3).
CostGridConfig SmallConfig() {
    CostGridConfig c;
    c.resolution_m = 0.1;
    c.width_cells = 100;
    c.height_cells = 60;
    c.origin_x_m = -1.0;
    c.origin_y_m = -3.0;
    return c;
}

int CostAt(const GridLayer& layer, double x, double y) {
    const auto c = WorldToCell(layer, x, y);
    EXPECT_TRUE(c.has_value()) << x << ", " << y;
    if (!c) return -1;
    return layer.cost[static_cast<size_t>(c->y() * layer.width + c->x())];
}

/// Naive reference: every cell whose square the segment a -> b (clipped to max_range) crosses
/// with positive length, except the cell of b. Exact segment-box clipping per cell.
std::set<std::pair<int, int>> NaiveRayCells(const GridLayer& layer, const Eigen::Vector2d& a,
                                            const Eigen::Vector2d& b, double max_range) {
    std::set<std::pair<int, int>> cells;
    const Eigen::Vector2d d = b - a;
    const double t_end = std::min(1.0, max_range / d.norm());
    const auto end = WorldToCell(layer, b.x(), b.y());
    for (int iy = 0; iy < layer.height; ++iy)
        for (int ix = 0; ix < layer.width; ++ix) {
            double t0 = 0.0, t1 = t_end;
            for (int k = 0; k < 2; ++k) {
                const double lo = (k == 0 ? layer.origin_x_m + ix * layer.resolution_m
                                          : layer.origin_y_m + iy * layer.resolution_m);
                const double hi = lo + layer.resolution_m;
                double ta = (lo - a[k]) / d[k], tb = (hi - a[k]) / d[k];
                if (ta > tb) std::swap(ta, tb);
                t0 = std::max(t0, ta);
                t1 = std::min(t1, tb);
            }
            if (t0 < t1 && !(end && end->x() == ix && end->y() == iy)) cells.insert({ix, iy});
        }
    return cells;
}

TEST(CostGrid, DefaultsAreTheDocumentedValuesAndValid) {
    const CostGridConfig c;
    EXPECT_DOUBLE_EQ(c.resolution_m, 0.05);
    EXPECT_EQ(c.width_cells, 400);
    EXPECT_EQ(c.height_cells, 400);
    EXPECT_DOUBLE_EQ(c.origin_x_m, -10.0);
    EXPECT_DOUBLE_EQ(c.origin_y_m, -10.0);
    EXPECT_DOUBLE_EQ(c.dynamic_horizon_s, 1.5);
    EXPECT_DOUBLE_EQ(c.object_radius_m, 0.3);
    EXPECT_DOUBLE_EQ(c.uncertain_lifetime_s, 1.0);
    EXPECT_EQ(c.static_hit_increment, 60);
    EXPECT_EQ(c.static_clear_decrement, 40);
    EXPECT_DOUBLE_EQ(c.max_raytrace_range_m, 5.0);
    EXPECT_EQ(c.rolling, "auto");
    EXPECT_EQ(Validate(c), "");
    EXPECT_EQ(kLethalCost, 254);
    EXPECT_EQ(kDynamicHorizonCost, 50);
}

TEST(CostGrid, ValidateRejectsEachBadField) {
    auto expect_bad = [](auto mutate, const std::string& field) {
        CostGridConfig c;
        mutate(c);
        const std::string msg = Validate(c);
        EXPECT_NE(msg.find(field), std::string::npos) << "'" << msg << "' for " << field;
    };
    expect_bad([](CostGridConfig& c) { c.resolution_m = 0.0; }, "resolution_m");
    expect_bad([](CostGridConfig& c) { c.resolution_m = NAN; }, "resolution_m");
    expect_bad([](CostGridConfig& c) { c.resolution_m = 1e-9; },
               "resolution_m must be in [0.001, 10]");
    expect_bad([](CostGridConfig& c) { c.resolution_m = 1e3; }, "resolution_m");
    expect_bad([](CostGridConfig& c) { c.width_cells = c.height_cells = 20000; },
               "width_cells x height_cells must be at most 16000000 cells");
    expect_bad([](CostGridConfig& c) { c.width_cells = 0; }, "width_cells");
    expect_bad([](CostGridConfig& c) { c.width_cells = 20001; }, "width_cells");
    expect_bad([](CostGridConfig& c) { c.height_cells = -1; }, "height_cells");
    expect_bad([](CostGridConfig& c) { c.height_cells = 20001; }, "height_cells");
    expect_bad([](CostGridConfig& c) { c.origin_x_m = INFINITY; }, "origin_x_m");
    expect_bad([](CostGridConfig& c) { c.origin_y_m = NAN; }, "origin_y_m");
    expect_bad([](CostGridConfig& c) { c.dynamic_horizon_s = -0.1; }, "dynamic_horizon_s");
    expect_bad([](CostGridConfig& c) { c.object_radius_m = -0.1; }, "object_radius_m");
    expect_bad([](CostGridConfig& c) { c.uncertain_lifetime_s = 0.0; }, "uncertain_lifetime_s");
    expect_bad([](CostGridConfig& c) { c.static_hit_increment = 0; }, "static_hit_increment");
    expect_bad([](CostGridConfig& c) { c.static_hit_increment = 255; }, "static_hit_increment");
    expect_bad([](CostGridConfig& c) { c.static_clear_decrement = 0; }, "static_clear_decrement");
    expect_bad([](CostGridConfig& c) { c.static_clear_decrement = 300; }, "static_clear_decrement");
    expect_bad([](CostGridConfig& c) { c.max_raytrace_range_m = 0.0; }, "max_raytrace_range_m");
    expect_bad([](CostGridConfig& c) { c.rolling = "yes"; }, "rolling must be one of");
    expect_bad([](CostGridConfig& c) { c.rolling = "Auto"; }, "rolling");
    // The boundaries themselves are valid.
    CostGridConfig edge;
    edge.width_cells = edge.height_cells = 1;
    edge.dynamic_horizon_s = 0.0;
    edge.static_hit_increment = edge.static_clear_decrement = 254;
    EXPECT_EQ(Validate(edge), "");
}

TEST(CostGrid, WorldToCellBoundsAtEdgesAndNegativeCoordinates) {
    const GridLayer layer = CostGrid(SmallConfig()).static_layer();
    EXPECT_EQ(WorldToCell(layer, -1.0, -3.0), Eigen::Vector2i(0, 0));
    EXPECT_EQ(WorldToCell(layer, -0.95, -2.45), Eigen::Vector2i(0, 5));
    EXPECT_EQ(WorldToCell(layer, 8.999, 2.999), Eigen::Vector2i(99, 59));
    EXPECT_EQ(WorldToCell(layer, 0.0, 0.0), Eigen::Vector2i(10, 30));
    EXPECT_FALSE(WorldToCell(layer, 9.0, 0.0).has_value());  // right edge is exclusive
    EXPECT_FALSE(WorldToCell(layer, 0.0, 3.0).has_value());
    EXPECT_FALSE(WorldToCell(layer, -1.0001, 0.0).has_value());
    EXPECT_FALSE(WorldToCell(layer, 0.0, -3.0001).has_value());
    EXPECT_FALSE(WorldToCell(layer, NAN, 0.0).has_value());
    EXPECT_FALSE(WorldToCell(layer, 1e300, 0.0).has_value());
    const Eigen::Vector2d c = CellCenter(layer, 0, 5);
    EXPECT_NEAR(c.x(), -0.95, 1e-12);
    EXPECT_NEAR(c.y(), -2.45, 1e-12);
}

TEST(CostGrid, WallHitRepeatedlyBecomesLethal) {
    CostGrid grid(SmallConfig());
    const Eigen::Vector3f sensor(0.f, 0.f, 0.5f);
    // Many points per cell: a cell counts one hit per update, not one per point.
    const Cloud wall = test::MakeHorizontalPatch(3.02f, 3.08f, -1.f, 1.f, 1.f, 0.02f);
    for (int k = 1; k <= 4; ++k) {
        grid.UpdateStatic(sensor, wall, {});
        EXPECT_EQ(CostAt(grid.static_layer(), 3.05, 0.05), 60 * k);
    }
    grid.UpdateStatic(sensor, wall, {});
    EXPECT_EQ(CostAt(grid.static_layer(), 3.05, 0.05), kLethalCost);
    grid.UpdateStatic(sensor, wall, {});
    EXPECT_EQ(CostAt(grid.static_layer(), 3.05, 0.5), kLethalCost);  // saturates
    EXPECT_EQ(CostAt(grid.static_layer(), 1.55, 0.05), 0);  // free space in front stays free
    EXPECT_EQ(CostAt(grid.static_layer(), 4.05, 0.05), 0);  // behind the wall: unobserved
}

TEST(CostGrid, CellsAreUnobservedUntilARayAHitOrAPointReachesThem) {
    CostGrid grid(SmallConfig());
    const auto observed = [](const GridLayer& layer, double x, double y) {
        const auto c = WorldToCell(layer, x, y);
        return c && IsObserved(layer, static_cast<size_t>(c->y() * layer.width + c->x()));
    };
    EXPECT_FALSE(observed(grid.static_layer(), 1.05, 0.05));
    grid.UpdateStatic({0.f, 0.f, 0.5f}, {{3.05f, 0.05f, 0.5f}}, {{2.05f, 1.05f, 0.f}});
    grid.UpdateUncertain(0.0, {{6.05f, -2.05f, 0.5f}});
    for (const GridLayer& layer : {grid.static_layer(), grid.dynamic_layer(),
                                   grid.uncertain_layer(0.0), grid.Aggregate(0.0)}) {
        EXPECT_TRUE(observed(layer, 1.05, 0.05));   // on the ray to the hit
        EXPECT_TRUE(observed(layer, 3.05, 0.05));   // the hit
        EXPECT_TRUE(observed(layer, 2.05, 1.05));   // a clearing endpoint
        EXPECT_TRUE(observed(layer, 6.05, -2.05));  // an uncertain point
        EXPECT_FALSE(observed(layer, 4.05, 0.05));  // behind the hit
        EXPECT_FALSE(observed(layer, -0.55, 2.05));
    }
    EXPECT_EQ(CostAt(grid.static_layer(), 2.05, 1.05), 0);  // seen, not cleared below 0
}

TEST(CostGrid, RayThroughErroneousObstacleClearsIt) {
    CostGrid grid(SmallConfig());
    const Eigen::Vector3f sensor(0.f, 0.f, 0.5f);
    const Cloud ghost{{2.05f, 0.05f, 0.5f}};
    for (int k = 0; k < 5; ++k) grid.UpdateStatic(sensor, ghost, {});
    ASSERT_EQ(CostAt(grid.static_layer(), 2.05, 0.05), kLethalCost);
    // Now the sensor sees through it: a wall behind and the ground in between.
    const Cloud wall{{4.05f, 0.05f, 0.5f}};
    const Cloud ground{{3.05f, 0.05f, 0.f}};
    int expected = kLethalCost;
    for (int k = 0; k < 7; ++k) {
        grid.UpdateStatic(sensor, wall, ground);
        expected = std::max(0, expected - 40);  // one decrement per update, however many rays
        EXPECT_EQ(CostAt(grid.static_layer(), 2.05, 0.05), expected);
    }
    EXPECT_EQ(CostAt(grid.static_layer(), 4.05, 0.05), kLethalCost);
    EXPECT_EQ(CostAt(grid.static_layer(), 3.05, 0.05), 0);  // the clearing endpoint
}

TEST(CostGrid, HitWinsOverClearingWithinOneUpdate) {
    CostGrid grid(SmallConfig());
    const Eigen::Vector3f sensor(0.f, 0.f, 0.5f);
    // A low obstacle at x = 2 and a point behind it whose ray crosses its cell.
    const Cloud obstacle{{2.05f, 0.05f, 0.3f}};
    const Cloud behind{{4.05f, 0.05f, 0.f}};
    grid.UpdateStatic(sensor, obstacle, behind);
    EXPECT_EQ(CostAt(grid.static_layer(), 2.05, 0.05), 60);
}

TEST(CostGrid, RaysClipToGridAndRange) {
    CostGridConfig config = SmallConfig();
    config.max_raytrace_range_m = 2.95;
    CostGrid grid(config);
    const GridLayer& layer = grid.static_layer();
    // Endpoint outside the grid: cleared up to the range, no hit anywhere.
    const Cloud far{{50.f, 0.05f, 0.5f}};
    const Cloud blocker = test::MakeHorizontalPatch(-0.95f, 8.95f, 0.05f, 0.05f, 0.5f, 0.1f);
    for (int k = 0; k < 5; ++k) grid.UpdateStatic({-2.f, 0.05f, 0.5f}, blocker, {});
    grid.UpdateStatic({0.f, 0.05f, 0.5f}, far, {});
    EXPECT_EQ(CostAt(layer, 1.55, 0.05), kLethalCost - 40);
    EXPECT_EQ(CostAt(layer, 2.95, 0.05), kLethalCost - 40);
    EXPECT_EQ(CostAt(layer, 3.05, 0.05), kLethalCost);  // beyond max_raytrace_range_m
    // A sensor outside the grid clears from where the ray enters the grid.
    const auto cells = RaytraceCells(layer, {-5.0, 0.05}, {0.05, 0.05}, 100.0);
    ASSERT_EQ(cells.size(), 10u);
    EXPECT_EQ(cells.front(), Eigen::Vector2i(0, 30));
    EXPECT_EQ(cells.back(), Eigen::Vector2i(9, 30));
    // A ray that misses the grid entirely clears nothing.
    EXPECT_TRUE(RaytraceCells(layer, {-5.0, -10.0}, {20.0, -9.0}, 100.0).empty());
    // Start and end in one cell: nothing before the endpoint.
    EXPECT_TRUE(RaytraceCells(layer, {0.01, 0.01}, {0.09, 0.02}, 100.0).empty());
}

TEST(CostGrid, RaytraceMatchesNaiveReferenceOnRandomRays) {
    const GridLayer layer = CostGrid(SmallConfig()).static_layer();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> ux(-3.0, 11.0), uy(-5.0, 5.0), ur(0.5, 12.0);
    for (int trial = 0; trial < 300; ++trial) {
        const Eigen::Vector2d a(ux(rng), uy(rng)), b(ux(rng), uy(rng));
        const double range = ur(rng);
        const auto cells = RaytraceCells(layer, a, b, range);
        std::set<std::pair<int, int>> got;
        for (size_t i = 0; i < cells.size(); ++i) {
            got.insert({cells[i].x(), cells[i].y()});
            if (i > 0) {  // traversal order: 4-connected steps
                EXPECT_EQ((cells[i] - cells[i - 1]).cwiseAbs().sum(), 1) << "trial " << trial;
            }
        }
        EXPECT_EQ(got.size(), cells.size()) << "a cell visited twice, trial " << trial;
        EXPECT_EQ(got, NaiveRayCells(layer, a, b, range)) << "trial " << trial;
    }
}

TEST(CostGrid, DynamicCostsExtendInVelocityDirectionNotBehind) {
    CostGrid grid(SmallConfig());
    grid.SetDynamic({{Eigen::Vector2d(0.05, 0.05), Eigen::Vector2d(1.0, 0.0), 0.3}});
    const GridLayer& d = grid.dynamic_layer();
    EXPECT_EQ(CostAt(d, 0.05, 0.05), kLethalCost);
    EXPECT_EQ(CostAt(d, 0.25, 0.05), kLethalCost);  // inside the footprint
    // Cell centre 1.05: first covered at t = (1.0 - 0.3) / 1 m/s = 0.7 s.
    EXPECT_EQ(CostAt(d, 1.05, 0.05), std::lround(254.0 - 204.0 * 0.7 / 1.5));
    EXPECT_EQ(CostAt(d, 1.75, 0.05), std::lround(254.0 - 204.0 * 1.4 / 1.5));  // near horizon
    EXPECT_EQ(CostAt(d, 1.95, 0.05), 0);
    EXPECT_EQ(CostAt(d, -0.35, 0.05), 0);  // behind the footprint
    EXPECT_EQ(CostAt(d, 1.05, 0.55), 0);   // beside the path
    int previous = kLethalCost;
    for (double x = 0.45; x < 1.8; x += 0.1) {  // decreasing along the velocity
        const int c = CostAt(d, x, 0.05);
        EXPECT_LT(c, previous) << x;
        EXPECT_GE(c, kDynamicHorizonCost) << x;
        previous = c;
    }
}

TEST(CostGrid, DynamicCostsMatchNaiveSweptDiscs) {
    CostGrid grid(SmallConfig());
    const std::vector<DynamicObstacle> obstacles{
        {Eigen::Vector2d(2.0, -1.0), Eigen::Vector2d(0.8, 0.9), 0.25},
        {Eigen::Vector2d(6.0, 1.5), Eigen::Vector2d(-1.2, 0.3), 0.45},
        {Eigen::Vector2d(8.8, -2.9), Eigen::Vector2d(0.5, -0.5), 0.3}};  // partly outside
    grid.SetDynamic(obstacles);
    const GridLayer& d = grid.dynamic_layer();
    for (int iy = 0; iy < d.height; ++iy)
        for (int ix = 0; ix < d.width; ++ix) {
            const Eigen::Vector2d q = CellCenter(d, ix, iy);
            double expected = 0.0;
            for (const auto& o : obstacles) {
                const double r = std::max(o.radius_m, 0.3);
                for (int k = 0; k <= 3000; ++k) {  // discs every 0.5 ms along the path
                    const double t = 1.5 * k / 3000.0;
                    if ((q - o.position - o.velocity * t).norm() <= r)
                        expected = std::max(expected, 254.0 - 204.0 * t / 1.5);
                }
            }
            EXPECT_NEAR(d.cost[static_cast<size_t>(iy * d.width + ix)], expected, 1.0)
                << ix << ", " << iy;
        }
}

TEST(CostGrid, ZeroVelocityGivesOnlyTheFootprint) {
    CostGridConfig config = SmallConfig();
    config.object_radius_m = 0.2;
    CostGrid grid(config);
    // The obstacle's own radius wins over object_radius_m when larger.
    grid.SetDynamic({{Eigen::Vector2d(3.0, 0.0), Eigen::Vector2d::Zero(), 0.5}});
    const GridLayer& d = grid.dynamic_layer();
    int lethal = 0;
    for (int iy = 0; iy < d.height; ++iy)
        for (int ix = 0; ix < d.width; ++ix) {
            const bool inside = (CellCenter(d, ix, iy) - Eigen::Vector2d(3.0, 0.0)).norm() <= 0.5;
            const int c = d.cost[static_cast<size_t>(iy * d.width + ix)];
            EXPECT_EQ(c, inside ? kLethalCost : 0) << ix << ", " << iy;
            lethal += c == kLethalCost;
        }
    EXPECT_NEAR(lethal, 3.14159265 * 25.0, 8.0);  // pi r^2 / res^2 cells
    grid.SetDynamic({});                    // rebuilt, not accumulated
    EXPECT_TRUE(std::all_of(d.cost.begin(), d.cost.end(), [](auto c) { return c == 0; }));
}

TEST(CostGrid, UncertainCostsFadeAndVanishAfterLifetime) {
    CostGrid grid(SmallConfig());
    grid.UpdateUncertain(10.0, {{1.05f, 1.05f, 0.5f}, {20.f, 0.f, 0.f}});  // 2nd is outside
    EXPECT_EQ(CostAt(grid.uncertain_layer(10.0), 1.05, 1.05), kLethalCost);
    EXPECT_EQ(CostAt(grid.uncertain_layer(10.25), 1.05, 1.05), std::lround(254 * 0.75));
    EXPECT_EQ(CostAt(grid.uncertain_layer(10.5), 1.05, 1.05), 127);
    EXPECT_EQ(CostAt(grid.uncertain_layer(11.0), 1.05, 1.05), 0);
    EXPECT_EQ(CostAt(grid.uncertain_layer(15.0), 1.05, 1.05), 0);
    EXPECT_EQ(CostAt(grid.uncertain_layer(10.0), 2.05, 1.05), 0);  // never stamped
    grid.UpdateUncertain(10.8, {{1.05f, 1.05f, 0.5f}});            // seen again: refreshed
    EXPECT_EQ(CostAt(grid.uncertain_layer(11.3), 1.05, 1.05), 127);
    grid.UpdateUncertain(9.0, {{1.05f, 1.05f, 0.5f}});  // an older stamp does not win
    EXPECT_EQ(CostAt(grid.uncertain_layer(11.3), 1.05, 1.05), 127);
}

TEST(CostGrid, AggregateIsTheCellwiseMaximum) {
    CostGrid grid(SmallConfig());
    const Eigen::Vector3f sensor(0.f, 0.f, 0.5f);
    const Cloud wall = test::MakeHorizontalPatch(4.f, 4.2f, -2.f, 2.f, 1.f, 0.05f);
    for (int k = 0; k < 3; ++k) grid.UpdateStatic(sensor, wall, {});
    grid.SetDynamic({{Eigen::Vector2d(3.0, -1.0), Eigen::Vector2d(0.5, 1.0), 0.3}});
    grid.UpdateUncertain(1.0, test::MakeBlob({3.5f, 0.f, 0.5f}, 200, 0.4f, 3));
    const double t = 1.3;
    const GridLayer agg = grid.Aggregate(t);
    const GridLayer unc = grid.uncertain_layer(t);
    ASSERT_EQ(agg.cost.size(), static_cast<size_t>(100 * 60));
    EXPECT_EQ(agg.width, 100);
    EXPECT_EQ(agg.height, 60);
    EXPECT_DOUBLE_EQ(agg.origin_x_m, -1.0);
    int from_each[3] = {0, 0, 0};
    for (size_t i = 0; i < agg.cost.size(); ++i) {
        const int s = grid.static_layer().cost[i], d = grid.dynamic_layer().cost[i];
        const int u = unc.cost[i];
        EXPECT_EQ(agg.cost[i], std::max({s, d, u})) << i;
        from_each[0] += s > std::max(d, u);
        from_each[1] += d > std::max(s, u);
        from_each[2] += u > std::max(s, d);
    }
    for (const int n : from_each) EXPECT_GT(n, 0);  // each layer is the max somewhere
}

// Rolling window (costmap_2d's rolling_window / updateOrigin).

CostGridConfig RollingConfig(const char* rolling) {
    CostGridConfig c = SmallConfig();
    c.rolling = rolling;
    return c;
}

Eigen::Vector2d Origin(const GridLayer& layer) { return {layer.origin_x_m, layer.origin_y_m}; }

bool ObservedAt(const GridLayer& layer, double x, double y) {
    const auto c = WorldToCell(layer, x, y);
    return c && IsObserved(layer, static_cast<size_t>(c->y() * layer.width + c->x()));
}

TEST(CostGrid, ABadRollingValueIsRejectedNamingCostGridRolling) {
    try {
        CostGrid grid(RollingConfig("sometimes"));
        FAIL() << "no error for rolling: sometimes";
    } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("cost_grid.rolling"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("sometimes"), std::string::npos) << e.what();
    }
    for (const char* good : {"off", "on", "auto"}) EXPECT_EQ(Validate(RollingConfig(good)), "");
}

TEST(CostGrid, ShiftByWholeCellsKeepsEveryLayerAtItsWorldPosition) {
    CostGrid grid(RollingConfig("on"));
    const Eigen::Vector3f sensor(4.f, 0.f, 0.5f);
    const Cloud pillar = test::MakeHorizontalPatch(6.f, 6.18f, 0.5f, 0.68f, 1.f, 0.03f);
    for (int k = 0; k < 5; ++k) grid.UpdateStatic(sensor, pillar, {});
    grid.SetDynamic({{Eigen::Vector2d(5.0, -1.0), Eigen::Vector2d::Zero(), 0.3}});
    grid.UpdateUncertain(2.0, {{5.55f, 1.55f, 0.5f}});
    const GridLayer before = grid.Aggregate(2.0);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> dx(-1.5, 1.5), dy(-1.0, 1.0);
    for (int k = 0; k < 40; ++k) {
        // Near the objects, so that they stay inside the 10 m x 6 m window.
        const Eigen::Vector2d robot(5.8 + dx(rng), 0.3 + dy(rng));
        grid.CenterOn(robot);
        const GridLayer& s = grid.static_layer();
        // The origin stays on the configured lattice, within one cell of robot - half size.
        const Eigen::Vector2d cells = (Origin(s) - Eigen::Vector2d(-1.0, -3.0)) / 0.1;
        EXPECT_NEAR(cells.x(), std::round(cells.x()), 1e-9);
        EXPECT_NEAR(cells.y(), std::round(cells.y()), 1e-9);
        EXPECT_LT((Origin(s) - (robot - Eigen::Vector2d(5.0, 3.0))).cwiseAbs().maxCoeff(), 0.1);
        EXPECT_EQ(Origin(grid.dynamic_layer()), Origin(s));
        const GridLayer now = grid.Aggregate(2.0);
        for (const auto& [x, y] :
             {std::pair{6.05, 0.55}, {6.15, 0.65}, {5.05, -1.05}, {5.55, 1.55}}) {
            EXPECT_EQ(CostAt(now, x, y), CostAt(before, x, y)) << x << ", " << y << " at " << k;
            EXPECT_EQ(ObservedAt(now, x, y), ObservedAt(before, x, y));
        }
        EXPECT_EQ(CostAt(s, 6.05, 0.55), kLethalCost);
        EXPECT_TRUE(ObservedAt(s, 6.05, 0.55));
        EXPECT_EQ(CostAt(grid.dynamic_layer(), 5.05, -1.05), kLethalCost);
        EXPECT_EQ(CostAt(grid.uncertain_layer(2.0), 5.55, 1.55), kLethalCost);
        EXPECT_EQ(std::count(now.cost.begin(), now.cost.end(), kLethalCost),
                  std::count(before.cost.begin(), before.cost.end(), kLethalCost));
    }
}

TEST(CostGrid, CellsThatLeaveAreDroppedAndCellsThatEnterAreUnknown) {
    CostGrid grid(RollingConfig("on"));
    grid.CenterOn({4.0, 0.0});  // origin (-1, -3): where it was
    ASSERT_EQ(Origin(grid.static_layer()), Eigen::Vector2d(-1.0, -3.0));
    for (int k = 0; k < 5; ++k) grid.UpdateStatic({0.f, 0.f, 0.5f}, {{1.05f, 0.05f, 0.5f}}, {});
    grid.UpdateUncertain(0.0, {{1.05f, 1.05f, 0.5f}});
    ASSERT_EQ(CostAt(grid.static_layer(), 1.05, 0.05), kLethalCost);
    grid.CenterOn({7.5, 0.0});  // 3.5 m on: x in [2.5, 12.5), the obstacle left
    EXPECT_DOUBLE_EQ(grid.static_layer().origin_x_m, 2.5);
    EXPECT_FALSE(WorldToCell(grid.static_layer(), 1.05, 0.05).has_value());
    grid.CenterOn({4.0, 0.0});  // back: the cells re-enter, unknown
    for (const GridLayer& layer : {grid.static_layer(), grid.dynamic_layer(),
                                   grid.uncertain_layer(0.0), grid.Aggregate(0.0)}) {
        EXPECT_EQ(CostAt(layer, 1.05, 0.05), 0);
        EXPECT_EQ(CostAt(layer, 1.05, 1.05), 0);
        EXPECT_FALSE(ObservedAt(layer, 1.05, 0.05));
        EXPECT_FALSE(ObservedAt(layer, 0.55, 0.05));  // was on the ray
        EXPECT_TRUE(
            std::all_of(layer.cost.begin(), layer.cost.end(), [](auto c) { return c == 0; }));
    }
    // Every cell observed before lay left of x = 2.5: none is observed now.
    const std::vector<std::uint8_t>& seen = grid.static_layer().observed;
    EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](auto o) { return o == 0; }));
    // A move of more than the window empties it and lands on the lattice.
    grid.UpdateStatic({4.f, 0.f, 0.5f}, {{5.05f, 0.05f, 0.5f}}, {});
    grid.CenterOn({1000.04, -500.0});
    EXPECT_NEAR(grid.static_layer().origin_x_m, 995.0, 1e-9);
    EXPECT_NEAR(grid.static_layer().origin_y_m, -503.0, 1e-9);
    EXPECT_TRUE(std::all_of(grid.static_layer().cost.begin(), grid.static_layer().cost.end(),
                            [](auto c) { return c == 0; }));
}

TEST(CostGrid, MovesUnderOneCellDoNotShift) {
    CostGrid grid(RollingConfig("on"));
    grid.UpdateStatic({4.f, 0.f, 0.5f}, {{5.05f, 0.05f, 0.5f}}, {});
    const std::vector<std::uint8_t> cost = grid.static_layer().cost;
    for (const Eigen::Vector2d& xy :
         {Eigen::Vector2d(4.09, 0.0), Eigen::Vector2d(3.91, 0.09), Eigen::Vector2d(4.0, -0.099)}) {
        grid.CenterOn(xy);
        EXPECT_EQ(Origin(grid.static_layer()), Eigen::Vector2d(-1.0, -3.0)) << xy.transpose();
        EXPECT_EQ(grid.static_layer().cost, cost);
    }
    grid.CenterOn({4.1, 0.0});  // one whole cell
    EXPECT_NEAR(grid.static_layer().origin_x_m, -0.9, 1e-12);
    grid.CenterOn({4.05, 0.0});  // half a cell back: stays (costmap_2d truncates)
    EXPECT_NEAR(grid.static_layer().origin_x_m, -0.9, 1e-12);
    EXPECT_EQ(CostAt(grid.static_layer(), 5.05, 0.05), 60);
}

TEST(CostGrid, RollingOffNeverMoves) {
    CostGridConfig config = RollingConfig("off");
    config.max_raytrace_range_m = INFINITY;
    CostGrid grid(config);
    for (const Eigen::Vector2d& xy :
         {Eigen::Vector2d(4.0, 0.0), Eigen::Vector2d(8.5, 2.9), Eigen::Vector2d(100.0, -40.0)}) {
        grid.Follow(xy);
        EXPECT_EQ(Origin(grid.static_layer()), Eigen::Vector2d(-1.0, -3.0));
        EXPECT_FALSE(grid.rolling());
    }
}

TEST(CostGrid, RollingOnCentresOnTheSensorFromTheFirstFrame) {
    CostGrid grid(RollingConfig("on"));
    EXPECT_TRUE(grid.rolling());
    grid.Follow({0.0, 0.0});
    EXPECT_NEAR(grid.static_layer().origin_x_m, -5.0, 1e-12);
    EXPECT_NEAR(grid.static_layer().origin_y_m, -3.0, 1e-12);
}

TEST(CostGrid, AutoStaysFixedInsideAndRollsOnceTheRangeReachesTheEdge) {
    CostGridConfig config = RollingConfig("auto");
    config.max_raytrace_range_m = 2.0;  // x in [1, 7], y in [-1, 1] keeps the rays inside
    CostGridConfig off = config;
    off.rolling = "off";
    CostGrid rolling(config), fixed(off);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> ux(1.0, 7.0), uy(-1.0, 1.0);
    for (int k = 0; k < 50; ++k) {  // a random drive inside: the same grid as a fixed one
        const Eigen::Vector3f sensor(static_cast<float>(ux(rng)), static_cast<float>(uy(rng)),
                                     0.5f);
        const Cloud hits = test::RandomCloud(30, -4.f, 10.f, static_cast<unsigned>(k));
        for (CostGrid* g : {&rolling, &fixed}) {
            g->Follow(sensor.head<2>().cast<double>());
            g->UpdateStatic(sensor, hits, {});
            g->UpdateUncertain(0.1 * k, {hits.front()});
        }
        ASSERT_FALSE(rolling.rolling()) << sensor.transpose();
    }
    EXPECT_EQ(rolling.static_layer().cost, fixed.static_layer().cost);
    EXPECT_EQ(rolling.Aggregate(5.0).observed, fixed.Aggregate(5.0).observed);
    EXPECT_EQ(rolling.uncertain_layer(5.0).cost, fixed.uncertain_layer(5.0).cost);
    rolling.Follow({7.01, 0.0});  // the range now reaches past x = 9: it rolls, centred
    EXPECT_TRUE(rolling.rolling());
    EXPECT_NEAR(rolling.static_layer().origin_x_m, 2.0, 1e-12);
    EXPECT_DOUBLE_EQ(rolling.static_layer().origin_y_m, -3.0);
    rolling.Follow({3.0, 0.0});  // and keeps rolling, inside again
    EXPECT_NEAR(rolling.static_layer().origin_x_m, -2.0, 1e-12);
}

}  // namespace
}  // namespace dynobs
