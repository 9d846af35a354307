/// Micro-benchmarks of the pipeline's modules on one realistic frame (see bench_fixture.hpp),
/// in the rows of the paper's Table I. Each reports wall-clock ms per call. Run:
///   dynobs_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <optional>

#include <opencv2/core/utility.hpp>

#include "bench_fixture.hpp"
#include "dynobs/core/cost_grid.hpp"
#include "dynobs/core/dbscan.hpp"
#include "dynobs/core/filters.hpp"
#include "dynobs/core/motion_classifier.hpp"
#include "dynobs/core/point_cloud.hpp"
#include "dynobs/core/stereo.hpp"
#include "dynobs/core/stereo_odometry.hpp"

namespace dynobs::bench {
namespace {

/// Reports an input size next to the time (constant per run, so aggregates leave it unchanged).
void Size(benchmark::State& state, const char* name, size_t n) {
    state.counters[name] = benchmark::Counter(static_cast<double>(n));
}

void RunSgbm(benchmark::State& state, const StereoConfig& config) {
    const ModuleInputs& in = DemoInputs();
    SgbmDisparity sgbm(config);
    for (auto _ : state) benchmark::DoNotOptimize(sgbm.Compute(in.left, in.right));
    Size(state, "width", static_cast<size_t>(in.left.cols));
}

/// The pipeline's default: MODE_SGBM_3WAY + WLS at downsample 2 (752x480 -> 376x240).
void BM_Sgbm3WayWls(benchmark::State& state) { RunSgbm(state, PipelineConfig{}.stereo); }

/// OpenCV's default MODE_SGBM (5 paths) + WLS.
void BM_SgbmDefaultModeWls(benchmark::State& state) {
    StereoConfig config = PipelineConfig{}.stereo;
    config.three_way = false;
    RunSgbm(state, config);
}

/// The same stage with stereo.matcher sgm: both views from one aggregation, then the same WLS.
void BM_SgmWls(benchmark::State& state) {
    StereoConfig config = PipelineConfig{}.stereo;
    config.matcher = "sgm";
    RunSgbm(state, config);
}

/// 3-way SGBM alone (no right matcher, no WLS filter, no confidence mask).
void BM_SgbmNoWls(benchmark::State& state) {
    StereoConfig config = PipelineConfig{}.stereo;
    config.wls_filter = false;
    RunSgbm(state, config);
}

void BM_DisparityToCloud(benchmark::State& state) {
    const ModuleInputs& in = DemoInputs();
    for (auto _ : state) benchmark::DoNotOptimize(DisparityToCloud(in.disparity, in.camera_d));
    Size(state, "points", in.points_camera.size());
}

/// The whole of Section III-B: crops, transform, voxel and radius filters.
void BM_FilterCloud(benchmark::State& state) {
    const ModuleInputs& in = DemoInputs();
    for (auto _ : state)
        benchmark::DoNotOptimize(FilterCloud(in.points_camera, in.T_world_camera, in.config.filter));
    Size(state, "points", in.points_camera.size());
    Size(state, "filtered", in.filtered.size());
}

/// The part of FilterCloud before the voxel filter: depth crop, transform, height crop.
void BM_CropAndTransform(benchmark::State& state) {
    const ModuleInputs& in = DemoInputs();
    const FilterConfig& fc = in.config.filter;
    for (auto _ : state) {
        benchmark::DoNotOptimize(CropHeight(
            TransformCloud(CropDepth(in.points_camera, fc.max_depth_m), in.T_world_camera),
            fc.min_height_m, fc.max_height_m));
    }
    Size(state, "dense", in.dense.size());
}

void BM_VoxelFilter(benchmark::State& state) {
    const ModuleInputs& in = DemoInputs();
    for (auto _ : state)
        benchmark::DoNotOptimize(VoxelFilter(in.dense, in.config.filter.voxel_size_m));
    Size(state, "dense", in.dense.size());
    Size(state, "voxels", in.voxels.size());
}

void BM_RadiusOutlierRemoval(benchmark::State& state) {
    const ModuleInputs& in = DemoInputs();
    const FilterConfig& fc = in.config.filter;
    for (auto _ : state)
        benchmark::DoNotOptimize(RadiusOutlierRemoval(in.voxels, fc.radius_m, fc.min_neighbors));
    Size(state, "voxels", in.voxels.size());
    Size(state, "filtered", in.filtered.size());
}

void BM_Dbscan(benchmark::State& state) {
    const ModuleInputs& in = DemoInputs();
    for (auto _ : state) benchmark::DoNotOptimize(Dbscan(in.filtered, in.config.clustering));
    Size(state, "filtered", in.filtered.size());
    Size(state, "clusters", in.clusters.size());
}

/// Section III-D against the frame 0.4 s earlier (the overload that builds its own grid, as the
/// pipeline calls it).
void BM_VoteClusters(benchmark::State& state) {
    const ModuleInputs& in = DemoInputs();
    for (auto _ : state) {
        benchmark::DoNotOptimize(VoteClusters(in.current.filtered, in.current.time_s, in.clusters,
                                              in.track_ids, in.previous, in.config.classification));
    }
    Size(state, "clusters", in.clusters.size());
    Size(state, "prev_dense", in.previous.dense.size());
}

/// Section III-H: the three layers, as Pipeline::Process updates them once per frame.
void BM_CostGridUpdate(benchmark::State& state) {
    const ModuleInputs& in = DemoInputs();
    CostGrid grid(in.config.cost_grid);
    double time_s = in.current.time_s;
    for (auto _ : state) {
        grid.UpdateStatic(in.sensor_world, in.static_points, in.clearing);
        grid.SetDynamic(in.dynamic);
        grid.UpdateUncertain(time_s, in.uncertain_points);
        time_s += 0.05;
    }
    Size(state, "static", in.static_points.size());
    Size(state, "clearing", in.clearing.size());
    Size(state, "uncertain", in.uncertain_points.size());
    Size(state, "dynamic", in.dynamic.size());
}

/// Issue 13, the stereo worker's part: tracking the corners of one frame into the next of
/// DemoSequence() (the robot drives, a person crosses) and reading their disparity.
void BM_FeatureTracker(benchmark::State& state) {
    const Sequence& seq = DemoSequence();
    const PipelineConfig config;
    FeatureTracker tracker(config.odometry.features);
    size_t i = 0, features = 0;
    for (auto _ : state) {
        const Frame& f = seq.frames[i++ % seq.frames.size()];
        features += tracker.Track(f.stereo.left, f.disparity, config.stereo.downsample_factor)
                        .features.size();
    }
    Size(state, "features", features / std::max<size_t>(1, i));
}

/// Issue 13, the core's part: the pose of each frame of DemoSequence() from its tracked
/// corners (PnP RANSAC, Gauss-Newton, keyframes), the tracking done beforehand.
void BM_StereoOdometryPose(benchmark::State& state) {
    const Sequence& seq = DemoSequence();
    const PipelineConfig config;
    FeatureTracker tracker(config.odometry.features);
    std::vector<FeatureFrame> tracked;
    std::vector<Cloud> clouds;
    const PinholeCamera camera_d = seq.camera.Downsampled(config.stereo.downsample_factor);
    for (const Frame& f : seq.frames) {
        tracked.push_back(tracker.Track(f.stereo.left, f.disparity, config.stereo.downsample_factor));
        clouds.push_back(DisparityToCloud(f.disparity, camera_d));
    }
    size_t i = 0;
    std::optional<StereoOdometry> odometry;
    for (auto _ : state) {
        if (i % seq.frames.size() == 0) {  // the sequence again from its start, a new odometry
            state.PauseTiming();
            odometry.emplace(config.odometry, config.input_health);
            state.ResumeTiming();
        }
        const size_t k = i++ % seq.frames.size();
        OdometryStatus status;
        benchmark::DoNotOptimize(odometry->Estimate(seq.frames[k].stereo.time_s, tracked[k], {},
                                                    clouds[k], seq.camera, &status));
    }
}

DYNOBS_BENCH(BM_FeatureTracker);
DYNOBS_BENCH(BM_StereoOdometryPose);
DYNOBS_BENCH(BM_Sgbm3WayWls);
DYNOBS_BENCH(BM_SgmWls);
DYNOBS_BENCH(BM_SgbmDefaultModeWls);
DYNOBS_BENCH(BM_SgbmNoWls);
DYNOBS_BENCH(BM_DisparityToCloud);
DYNOBS_BENCH(BM_FilterCloud);
DYNOBS_BENCH(BM_CropAndTransform);
DYNOBS_BENCH(BM_VoxelFilter);
DYNOBS_BENCH(BM_RadiusOutlierRemoval);
DYNOBS_BENCH(BM_Dbscan);
DYNOBS_BENCH(BM_VoteClusters);
DYNOBS_BENCH(BM_CostGridUpdate);
#undef DYNOBS_BENCH

}  // namespace
}  // namespace dynobs::bench

int main(int argc, char** argv) {
    // OpenCV's thread pool is process-wide. The Pipeline constructor sets it from
    // PipelineConfig::num_threads (default 2); set the same here so that the stereo benchmarks,
    // which build no Pipeline, run on the same two threads as the pipeline benchmarks.
    cv::setNumThreads(2);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
