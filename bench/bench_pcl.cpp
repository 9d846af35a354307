/// The PCL baseline (src/dynobs/baseline/) against the dynobs core, side by side in one
/// process on the same inputs: each step at frame kModuleFrame of DemoScene() (see
/// bench_fixture.hpp), and the whole core (filter -> DBSCAN -> vote) on that frame and over
/// the demo sequence. Both sides vote without the occlusion test, which PCL has no part for.
/// Wall-clock ms per call. Run:
///   dynobs_bench --benchmark_filter=BM_Core --benchmark_repetitions=5
///                --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>

#include "bench_fixture.hpp"
#include "dynobs/baseline/pcl_core.hpp"
#include "dynobs/core/point_cloud.hpp"

namespace dynobs::bench {
namespace {

/// The module frame as the baseline's input, with the pipeline's configs.
baseline::CoreFrame ModuleFrame(const ModuleInputs& in) {
    return {in.T_world_camera, in.current.time_s, in.points_camera, in.camera_d};
}

baseline::CoreConfig CoreConfigOf(const PipelineConfig& c) {
    baseline::CoreConfig config{c.filter, c.clustering, c.classification};
    config.classifier.occlusion_samples = 0;
    return config;
}

/// Every frame of DemoSequence() from kWarmupFrames on, with the voting frame delta earlier.
struct SequenceInput {
    baseline::CoreFrame frame;
    ClassifierFrame previous;
};

const std::vector<SequenceInput>& CoreSequence() {
    static const std::vector<SequenceInput> inputs = [] {
        const Sequence& seq = DemoSequence();
        const baseline::CoreConfig config = CoreConfigOf(PipelineConfig{});
        const PinholeCamera camera_d =
            seq.camera.Downsampled(PipelineConfig{}.stereo.downsample_factor);
        std::vector<baseline::CoreFrame> frames;
        for (const Frame& f : seq.frames) {
            frames.push_back({f.stereo.T_world_camera.cast<float>(), f.stereo.time_s,
                              DisparityToCloud(f.disparity, camera_d), camera_d});
        }
        const double dt_s = frames[1].time_s - frames[0].time_s;
        const auto back = static_cast<size_t>(std::lround(config.classifier.delta_s / dt_s));
        std::vector<SequenceInput> out;
        for (size_t i = kWarmupFrames; i < frames.size(); ++i) {
            const baseline::CoreFrame& before = frames[i - back];
            const auto result = baseline::RunDynobsCore(before, {}, config);
            out.push_back({frames[i], baseline::VotingFrame(before, result, config)});
        }
        return out;
    }();
    return inputs;
}

template <typename F>
void Time(benchmark::State& state, F&& f) {
    for (auto _ : state) benchmark::DoNotOptimize(f());
}

// Crops: camera z, then world z.
void BM_Core_CropDepth_dynobs(benchmark::State& s) {
    const ModuleInputs& in = DemoInputs();
    Time(s, [&] { return CropDepth(in.points_camera, in.config.filter.max_depth_m); });
}
void BM_Core_CropDepth_pcl(benchmark::State& s) {
    const ModuleInputs& in = DemoInputs();
    Time(s, [&] { return baseline::PclCropDepth(in.points_camera, in.config.filter.max_depth_m); });
}
/// The input of the height crop: the depth-cropped cloud in the world frame.
const Cloud& WorldCloud() {
    static const Cloud world = [] {
        const ModuleInputs& in = DemoInputs();
        return TransformCloud(CropDepth(in.points_camera, in.config.filter.max_depth_m),
                              in.T_world_camera);
    }();
    return world;
}
void BM_Core_CropHeight_dynobs(benchmark::State& s) {
    const FilterConfig& fc = DemoInputs().config.filter;
    Time(s, [&] { return CropHeight(WorldCloud(), fc.min_height_m, fc.max_height_m); });
}
void BM_Core_CropHeight_pcl(benchmark::State& s) {
    const FilterConfig& fc = DemoInputs().config.filter;
    Time(s, [&] {
        return baseline::PclCropHeight(WorldCloud(), fc.min_height_m, fc.max_height_m);
    });
}

// Voxel filter (l_l) on h^d: dynobs, PCL reproducing dynobs, pcl::VoxelGrid as it comes.
void BM_Core_VoxelFilter_dynobs(benchmark::State& s) {
    const ModuleInputs& in = DemoInputs();
    Time(s, [&] { return VoxelFilter(in.dense, in.config.filter.voxel_size_m); });
}
void BM_Core_VoxelFilter_pcl(benchmark::State& s) {
    const ModuleInputs& in = DemoInputs();
    Time(s, [&] { return baseline::PclVoxelFilter(in.dense, in.config.filter.voxel_size_m); });
}
void BM_Core_VoxelFilter_pclRaw(benchmark::State& s) {
    const ModuleInputs& in = DemoInputs();
    Time(s, [&] { return baseline::PclVoxelGridRaw(in.dense, in.config.filter.voxel_size_m); });
}

// Radius outlier removal (l_r, l_n) on the voxels.
void BM_Core_RadiusOutlierRemoval_dynobs(benchmark::State& s) {
    const ModuleInputs& in = DemoInputs();
    const FilterConfig& fc = in.config.filter;
    Time(s, [&] { return RadiusOutlierRemoval(in.voxels, fc.radius_m, fc.min_neighbors); });
}
void BM_Core_RadiusOutlierRemoval_pcl(benchmark::State& s) {
    const ModuleInputs& in = DemoInputs();
    const FilterConfig& fc = in.config.filter;
    Time(s, [&] {
        return baseline::PclRadiusOutlierRemoval(in.voxels, fc.radius_m, fc.min_neighbors);
    });
}

// The whole of Section III-B.
void BM_Core_FilterCloud_dynobs(benchmark::State& s) {
    const ModuleInputs& in = DemoInputs();
    Time(s, [&] { return FilterCloud(in.points_camera, in.T_world_camera, in.config.filter); });
}
void BM_Core_FilterCloud_pcl(benchmark::State& s) {
    const ModuleInputs& in = DemoInputs();
    Time(s, [&] {
        return baseline::PclFilterCloud(in.points_camera, in.T_world_camera, in.config.filter);
    });
}

// DBSCAN on h^s.
void BM_Core_Dbscan_dynobs(benchmark::State& s) {
    const ModuleInputs& in = DemoInputs();
    Time(s, [&] { return Dbscan(in.filtered, in.config.clustering); });
}
void BM_Core_Dbscan_pcl(benchmark::State& s) {
    const ModuleInputs& in = DemoInputs();
    Time(s, [&] { return baseline::PclDbscan(in.filtered, in.config.clustering); });
}

// Voting of the pipeline's clusters against h^d 0.4 s earlier (no occlusion test).
void BM_Core_Vote_dynobs(benchmark::State& s) {
    const ModuleInputs& in = DemoInputs();
    const ClassifierConfig c = CoreConfigOf(in.config).classifier;
    Time(s, [&] {
        return VoteClusters(in.current.filtered, in.current.time_s, in.clusters, in.track_ids,
                            in.previous, c);
    });
}
void BM_Core_Vote_pcl(benchmark::State& s) {
    const ModuleInputs& in = DemoInputs();
    const ClassifierConfig c = CoreConfigOf(in.config).classifier;
    Time(s, [&] {
        return baseline::PclVoteClusters(in.current.filtered, in.current.time_s, in.clusters,
                                         in.previous, c);
    });
}

// The whole core on the module frame, and frame after frame over the sequence.
void BM_Core_Whole_dynobs(benchmark::State& s) {
    const ModuleInputs& in = DemoInputs();
    const auto frame = ModuleFrame(in);
    const auto config = CoreConfigOf(in.config);
    Time(s, [&] { return baseline::RunDynobsCore(frame, in.previous, config); });
}
void BM_Core_Whole_pcl(benchmark::State& s) {
    const ModuleInputs& in = DemoInputs();
    const auto frame = ModuleFrame(in);
    const auto config = CoreConfigOf(in.config);
    Time(s, [&] { return baseline::RunPclCore(frame, in.previous, config); });
}
template <bool kPcl>
void RunSequence(benchmark::State& s) {
    const auto& inputs = CoreSequence();
    const auto config = CoreConfigOf(PipelineConfig{});
    size_t i = 0;
    for (auto _ : s) {
        const SequenceInput& in = inputs[i++ % inputs.size()];
        benchmark::DoNotOptimize(kPcl ? baseline::RunPclCore(in.frame, in.previous, config)
                                      : baseline::RunDynobsCore(in.frame, in.previous, config));
    }
    s.counters["frames"] = benchmark::Counter(static_cast<double>(inputs.size()));
}
void BM_Core_Sequence_dynobs(benchmark::State& s) { RunSequence<false>(s); }
void BM_Core_Sequence_pcl(benchmark::State& s) { RunSequence<true>(s); }

DYNOBS_BENCH(BM_Core_CropDepth_dynobs);
DYNOBS_BENCH(BM_Core_CropDepth_pcl);
DYNOBS_BENCH(BM_Core_CropHeight_dynobs);
DYNOBS_BENCH(BM_Core_CropHeight_pcl);
DYNOBS_BENCH(BM_Core_VoxelFilter_dynobs);
DYNOBS_BENCH(BM_Core_VoxelFilter_pcl);
DYNOBS_BENCH(BM_Core_VoxelFilter_pclRaw);
DYNOBS_BENCH(BM_Core_RadiusOutlierRemoval_dynobs);
DYNOBS_BENCH(BM_Core_RadiusOutlierRemoval_pcl);
DYNOBS_BENCH(BM_Core_FilterCloud_dynobs);
DYNOBS_BENCH(BM_Core_FilterCloud_pcl);
DYNOBS_BENCH(BM_Core_Dbscan_dynobs);
DYNOBS_BENCH(BM_Core_Dbscan_pcl);
DYNOBS_BENCH(BM_Core_Vote_dynobs);
DYNOBS_BENCH(BM_Core_Vote_pcl);
DYNOBS_BENCH(BM_Core_Whole_dynobs);
DYNOBS_BENCH(BM_Core_Whole_pcl);
DYNOBS_BENCH(BM_Core_Sequence_dynobs);
DYNOBS_BENCH(BM_Core_Sequence_pcl);
#undef DYNOBS_BENCH

}  // namespace
}  // namespace dynobs::bench
