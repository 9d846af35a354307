#include "bench_fixture.hpp"

#include <algorithm>
#include <cstdio>

#include "dynobs/core/point_cloud.hpp"
#include "dynobs/pipeline/cost_grid_input.hpp"
#include "dynobs/sim/renderer.hpp"

namespace dynobs::bench {

Sequence RenderSequence(const sim::Scene& scene, int first, int count, bool with_disparity) {
    const sim::Simulator sim(scene, 7);
    SgbmDisparity sgbm(PipelineConfig{}.stereo);
    Sequence seq;
    seq.camera = sim.camera();
    for (int i = first; i < first + count; ++i) {
        const sim::RenderedFrame f = sim.Render(i);
        Frame frame{StereoFrame{f.time_s, f.left, f.right, seq.camera, f.T_world_camera, true, {}, ""}, {}};
        if (with_disparity) frame.disparity = sgbm.Compute(f.left, f.right);
        seq.frames.push_back(std::move(frame));
    }
    return seq;
}

const Sequence& DemoSequence() {
    static const Sequence seq = RenderSequence(sim::DemoScene(), kDemoFirstFrame, kDemoFrames, true);
    return seq;
}

namespace {

/// The pipeline's result at every frame up to `last` (frames from kDemoFirstFrame), replaying
/// the precomputed disparities (identical to SGBM in the pipeline: it is deterministic).
std::vector<FrameResult> RunDemo(const PipelineConfig& config, int last) {
    const Sequence& seq = DemoSequence();
    auto source = std::make_unique<PrecomputedDisparity>(config.stereo);
    PrecomputedDisparity* replay = source.get();
    Pipeline pipeline(config, std::move(source));
    std::vector<FrameResult> results;
    for (int i = kDemoFirstFrame; i <= last; ++i) {
        const Frame& f = seq.frames[static_cast<size_t>(i - kDemoFirstFrame)];
        replay->Set(&f.disparity);
        results.push_back(pipeline.Process(f.stereo));
    }
    return results;
}

/// Track id per point of r.filtered, as the pipeline remembers a frame for later voting.
std::vector<int> PointTrackIds(const FrameResult& r) {
    std::vector<int> ids(r.filtered.size(), -1);
    for (size_t i = 0; i < ids.size(); ++i)
        if (r.point_labels[i] >= 0) ids[i] = r.objects[static_cast<size_t>(r.point_labels[i])].track_id;
    return ids;
}

/// The cost-grid inputs of the pipeline for frame result `r`.
void CostGridInputs(const FrameResult& r, ModuleInputs& in) {
    CostGridInput grid = MakeCostGridInput(r);
    in.static_points = std::move(grid.static_points);
    in.uncertain_points = std::move(grid.uncertain_points);
    in.dynamic = std::move(grid.dynamic);
    in.clearing = ClearingPoints(in.points_camera, in.T_world_camera,
                                 in.config.filter.max_depth_m, in.config.clearing_stride);
}

ModuleInputs MakeDemoInputs() {
    ModuleInputs in;
    const FilterConfig& fc = in.config.filter;
    const Frame& f = DemoSequence().frames[kModuleFrame - kDemoFirstFrame];
    in.left = f.stereo.left;
    in.right = f.stereo.right;
    in.camera_d = f.stereo.camera.Downsampled(in.config.stereo.downsample_factor);
    in.T_world_camera = f.stereo.T_world_camera.cast<float>();
    in.disparity = f.disparity;
    in.points_camera = DisparityToCloud(in.disparity, in.camera_d);
    in.dense = CropHeight(TransformCloud(CropDepth(in.points_camera, fc.max_depth_m), in.T_world_camera),
                          fc.min_height_m, fc.max_height_m);
    in.voxels = VoxelFilter(in.dense, fc.voxel_size_m);
    in.filtered = RadiusOutlierRemoval(in.voxels, fc.radius_m, fc.min_neighbors);

    const std::vector<FrameResult> results = RunDemo(in.config, kModuleFrame);
    const FrameResult& now = results.back();
    const FrameResult& before = results[kPreviousFrame - kDemoFirstFrame];
    if (now.filtered.size() != in.filtered.size())
        std::fprintf(stderr, "warning: manual h^s has %zu points, the pipeline's %zu\n",
                     in.filtered.size(), now.filtered.size());
    for (const TrackedObject& o : now.objects) {
        in.clusters.push_back(o.cluster);
        in.track_ids.push_back(o.track_id);
    }
    const double max_depth = fc.max_depth_m;
    in.current = {now.time_s, in.dense, now.filtered, std::vector<int>(now.filtered.size(), -1),
                  in.camera_d, in.T_world_camera, max_depth};
    const Frame& fb = DemoSequence().frames[kPreviousFrame - kDemoFirstFrame];
    const Eigen::Isometry3f T_wc_before = fb.stereo.T_world_camera.cast<float>();
    Cloud dense_before =
        FilterCloud(DisparityToCloud(fb.disparity, in.camera_d), T_wc_before, fc).dense;
    in.previous = {before.time_s, std::move(dense_before), before.filtered, PointTrackIds(before),
                   in.camera_d, T_wc_before, max_depth};
    in.sensor_world = in.T_world_camera.translation();
    CostGridInputs(now, in);
    return in;
}

}  // namespace

const ModuleInputs& DemoInputs() {
    static const ModuleInputs in = MakeDemoInputs();
    return in;
}

sim::Scene PeopleScene(int num_people) {
    sim::Scene s = sim::DemoScene();
    s.agents.clear();
    for (int i = 0; i < num_people; ++i) {
        sim::Agent a;
        const double x = 2.0 + 0.5 * (i % 6) + 0.1 * (i / 6);  // six lanes across the room
        const double y0 = -3.5 + 7.0 * static_cast<double>((i * 7) % 20) / 20.0;
        const double y1 = i % 2 == 0 ? 3.5 : -3.5;             // half walk left, half right
        a.path = sim::Path{{{x, y0}, {x, y1}, {x, -y1}, {x, y1}}, 0.9 + 0.1 * (i % 4), 0.0};
        a.height_m = 1.6 + 0.05 * (i % 5);
        const auto seed = static_cast<std::uint32_t>(200 + 3 * i);
        a.texture.seed = seed;
        a.legs_texture.seed = seed + 1;
        a.skin_texture.seed = seed + 2;
        s.agents.push_back(a);
    }
    return s;
}

sim::Scene SizedDemoScene(int width, int height) {
    sim::Scene s = sim::DemoScene();
    s.rig.width = width;
    s.rig.height = height;
    return s;
}

}  // namespace dynobs::bench
