/// The rolling cost grid on a 110 m drive (scenarios/long/straight_110m.yaml): the whole
/// pipeline, with the default cost_grid.rolling (auto), on the rendered frames with exact depth
/// (test_pipeline's RenderedDepthDisparity), checked against the scene's ground truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "dynobs/sim_io/scenario_yaml.hpp"
#include "sim_harness.hpp"

namespace dynobs {
namespace {

/// Distance from xy to the x-y footprint of a static box [m] (0 inside).
double DistanceToFootprint(const sim::StaticBox& box, const Eigen::Vector2d& xy) {
    const Eigen::Vector2d lo = box.min.head<2>(), hi = box.max.head<2>();
    return (xy - xy.cwiseMax(lo).cwiseMin(hi)).norm();
}

/// The highest cost of `layer` in the cells whose centres lie within radius_m of xy (-1: none
/// in the window).
int MaxCostNear(const GridLayer& layer, const Eigen::Vector2d& xy, double radius_m) {
    int best = -1;
    const int n = static_cast<int>(std::ceil(radius_m / layer.resolution_m)) + 1;
    const auto centre = WorldToCell(layer, xy.x(), xy.y());
    if (!centre) return best;
    for (int iy = std::max(0, centre->y() - n); iy <= std::min(layer.height - 1, centre->y() + n);
         ++iy)
        for (int ix = std::max(0, centre->x() - n);
             ix <= std::min(layer.width - 1, centre->x() + n); ++ix)
            if ((CellCenter(layer, ix, iy) - xy).norm() <= radius_m)
                best = std::max<int>(best, layer.cost[static_cast<size_t>(iy * layer.width + ix)]);
    return best;
}

/// Static cells of at least min_cost farther than margin_m from every box: obstacles the grid
/// put where there are none (a shift by the wrong number of cells puts them there).
int StrayStaticCells(const GridLayer& layer, const std::vector<sim::StaticBox>& boxes, int min_cost,
                     double margin_m) {
    int stray = 0;
    for (int iy = 0; iy < layer.height; ++iy)
        for (int ix = 0; ix < layer.width; ++ix) {
            if (layer.cost[static_cast<size_t>(iy * layer.width + ix)] < min_cost) continue;
            const Eigen::Vector2d c = CellCenter(layer, ix, iy);
            double nearest = std::numeric_limits<double>::infinity();
            for (const sim::StaticBox& b : boxes)
                nearest = std::min(nearest, DistanceToFootprint(b, c));
            stray += nearest > margin_m;
            if (nearest > margin_m)
                std::printf("stray %.2f %.2f cost %d d %.2f\n", c.x(), c.y(),
                            int(layer.cost[static_cast<size_t>(iy * layer.width + ix)]), nearest);
        }
    return stray;
}

Eigen::Vector2d FootprintCentre(const sim::StaticBox& box) {
    return (0.5 * (box.min + box.max)).head<2>();
}

TEST(RollingGrid, OnA110mDriveTheGridFollowsTheRobotDropsWhatItPassedAndKeepsTheWorldInPlace) {
    const Scenario scenario = LoadScenario(DYNOBS_SOURCE_DIR "/scenarios/long/straight_110m.yaml");
    const sim::Simulator sim(scenario.scene, scenario.seed, scenario.render);
    const std::vector<sim::StaticBox>& pillars = sim.scene().boxes;
    ASSERT_EQ(pillars.size(), 12u);
    const sim::StaticBox& passed = pillars[5];   // x = 55: 55 m behind the robot at the end
    const sim::StaticBox& behind = pillars[10];  // x = 105: passed 5 m before the end
    const sim::StaticBox& ahead = pillars[11];   // x = 113: 3 m ahead of where the robot stops
    const PipelineConfig config;  // cost_grid.rolling auto, 400 x 400 cells of 0.05 m
    const double res = config.cost_grid.resolution_m;
    const Eigen::Vector2d half =
        0.5 * res * Eigen::Vector2d(config.cost_grid.width_cells, config.cost_grid.height_cells);
    auto* depth = new test::RenderedDepthDisparity;
    Pipeline pipeline(config, std::unique_ptr<DisparitySource>(depth));
    const PinholeCamera camera = sim.camera();
    std::optional<int> passed_cost_then;  // the x = 55 pillar's cost when the robot was at 62 m
    int person_frames = 0, person_in_dynamic = 0, fixed_frames = 0, rolled_frames = 0;
    for (int i = 0; i < sim.num_frames(); ++i) {
        const sim::RenderedFrame f = sim.Render(i);
        depth->SetDepth(f.depth, camera);
        const StereoFrame frame{f.time_s, f.left, f.right, camera, f.T_world_camera, true, {}, ""};
        pipeline.Process(frame);
        const CostGrid& grid = pipeline.cost_grid();
        const GridLayer& s = grid.static_layer();
        const Eigen::Vector2d robot = f.T_world_camera.translation().head<2>();
        const Eigen::Vector2d origin(s.origin_x_m, s.origin_y_m);
        // Every layer in one place: Aggregate() takes their maximum cell by cell.
        ASSERT_EQ(Eigen::Vector2d(grid.dynamic_layer().origin_x_m, grid.dynamic_layer().origin_y_m),
                  origin);
        // auto: fixed while the 5 m raytrace range stays inside [-10, 10], centred after.
        if (robot.x() < 4.99) {
            ++fixed_frames;
            EXPECT_FALSE(grid.rolling()) << "t = " << f.time_s;
            EXPECT_EQ(origin, Eigen::Vector2d(-10.0, -10.0)) << "t = " << f.time_s;
        } else if (robot.x() > 5.01) {
            ++rolled_frames;
            EXPECT_TRUE(grid.rolling()) << "t = " << f.time_s;
            EXPECT_LT((origin - (robot - half)).cwiseAbs().maxCoeff(), res + 1e-9)
                << "t = " << f.time_s << ": origin " << origin.transpose() << ", robot "
                << robot.transpose();
        }
        if (!passed_cost_then && robot.x() >= 62.0)
            passed_cost_then = MaxCostNear(s, FootprintCentre(passed), 0.35);
        // The person in the dynamic layer, where she really is: scored where she is in view, at
        // least half visible and within 4.5 m (l_d = 5 m with room for her width).
        for (const sim::AgentState& a : f.agents) {
            const double range = (f.T_world_camera.inverse() * a.position).z();
            if (!a.in_fov || a.visible_fraction < 0.5 || range > 4.5) continue;
            ++person_frames;
            person_in_dynamic +=
                MaxCostNear(grid.dynamic_layer(), a.position.head<2>(), 0.4) == kLethalCost;
        }
    }
    EXPECT_GT(fixed_frames, 20);
    EXPECT_GT(rolled_frames, 500);
    const GridLayer& s = pipeline.cost_grid().static_layer();
    // The pillar passed 50 m ago was in the grid when the robot passed it, and is gone.
    ASSERT_TRUE(passed_cost_then.has_value());
    EXPECT_GE(*passed_cost_then, 127) << "the x = 55 m pillar never made it into the grid";
    EXPECT_FALSE(WorldToCell(s, FootprintCentre(passed).x(), FootprintCentre(passed).y()));
    // The pillars near the robot at their true world positions: an occupied cell on each
    // footprint (within a cell of it), none anywhere without a pillar.
    EXPECT_GE(MaxCostNear(s, FootprintCentre(behind), 0.2 + res), 127);
    EXPECT_GE(MaxCostNear(s, FootprintCentre(ahead), 0.2 + res), 127);
    EXPECT_EQ(StrayStaticCells(s, pillars, 127, res * 1.5), 0);
    // The person: lethal in the dynamic layer within 0.4 m of her true position.
    EXPECT_GE(person_frames, 15);
    EXPECT_GE(person_in_dynamic, 0.7 * person_frames)
        << person_in_dynamic << " of " << person_frames << " frames";
}

}  // namespace
}  // namespace dynobs
