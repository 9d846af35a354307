/// Whole-pipeline benchmarks: Pipeline::Process per frame over pre-rendered sequences, with the
/// per-module times of FrameResult::times as counters (mean ms per frame, Table I rows), and two
/// growth curves: against the number of people in view and against the image size.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <mutex>

#include "bench_fixture.hpp"

namespace dynobs::bench {
namespace {

inline constexpr int kPeopleFrames = 30;  ///< frames 20..49 of PeopleScene (t = 1.0 .. 2.45 s)
inline constexpr int kSizeFrames = 20;    ///< frames 20..39 of SizedDemoScene

/// Mean per frame over the timed iterations.
benchmark::Counter PerFrame(double sum) {
    return benchmark::Counter(sum, benchmark::Counter::kAvgIterations);
}

/// Processes the frames of `seq` in order. The first kWarmupFrames fill the voting history and
/// are not timed; each timed iteration is one later frame, so the benchmark must be registered
/// with Iterations(frames - kWarmupFrames). With `replay`, the precomputed disparities replace
/// SGBM + WLS, and Process() times everything after the matching (DisparityToCloud included).
void RunPipeline(benchmark::State& state, const Sequence& seq, bool replay) {
    const PipelineConfig config;
    auto source = replay ? std::make_unique<PrecomputedDisparity>(config.stereo) : nullptr;
    PrecomputedDisparity* replayed = source.get();
    Pipeline pipeline(config, std::move(source));
    auto process = [&](size_t i) {
        if (replayed != nullptr) replayed->Set(&seq.frames[i].disparity);
        return pipeline.Process(seq.frames[i].stereo);
    };
    for (size_t i = 0; i < kWarmupFrames; ++i) process(i);
    if (static_cast<size_t>(state.max_iterations) + kWarmupFrames > seq.frames.size()) {
        state.SkipWithError("more iterations than frames: register with Iterations()");
        return;
    }
    ModuleTimes sum;
    double clusters = 0.0, filtered = 0.0, dynamic = 0.0;
    size_t i = kWarmupFrames;
    for (auto _ : state) {
        const FrameResult r = process(i++);
        for (size_t m = 0; m < sum.ms.size(); ++m) sum.ms[m] += r.times.ms[m];
        clusters += static_cast<double>(r.objects.size());
        filtered += static_cast<double>(r.filtered.size());
        for (const TrackedObject& o : r.objects) dynamic += IsMoving(o.object_class) ? 1.0 : 0.0;
    }
    const auto ms = [&](Module m) { return sum.ms[static_cast<size_t>(m)]; };
    state.counters["pcg_ms"] = PerFrame(ms(Module::kPointCloudGeneration));
    state.counters["filter_ms"] = PerFrame(ms(Module::kFiltering));
    state.counters["cluster_ms"] = PerFrame(ms(Module::kClustering));
    state.counters["classify_ms"] = PerFrame(ms(Module::kClassification));
    state.counters["motion_ms"] = PerFrame(ms(Module::kMotion));
    state.counters["grid_ms"] = PerFrame(ms(Module::kCostGrid));
    state.counters["after_pcg_ms"] = PerFrame(sum.total_ms() - ms(Module::kPointCloudGeneration));
    state.counters["clusters"] = PerFrame(clusters);
    state.counters["moving"] = PerFrame(dynamic);
    state.counters["filtered"] = PerFrame(filtered);
}

/// A sequence per benchmark argument, rendered on first use and kept for the process.
template <typename Make>
const Sequence& Cached(int key, Make make) {
    static std::map<int, Sequence> cache;
    static std::mutex mutex;
    const std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(key);
    if (it == cache.end()) it = cache.emplace(key, make()).first;
    return it->second;
}

/// Pipeline::Process with SGBM + WLS, per frame of DemoScene() (752x480).
void BM_PipelineProcess(benchmark::State& state) { RunPipeline(state, DemoSequence(), false); }

/// Pipeline::Process on precomputed disparities: everything after the matching.
void BM_PipelineCore(benchmark::State& state) { RunPipeline(state, DemoSequence(), true); }

/// BM_PipelineCore with state.range(0) people walking in the room.
void BM_PipelineCoreVsPeople(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    const Sequence& seq = Cached(n, [n] {
        return RenderSequence(PeopleScene(n), kDemoFirstFrame, kPeopleFrames, true);
    });
    RunPipeline(state, seq, true);
}

/// BM_PipelineProcess at a rig of state.range(0) x state.range(1) pixels (matching at half).
void BM_PipelineVsImageSize(benchmark::State& state) {
    const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
    const Sequence& seq = Cached(w, [w, h] {
        return RenderSequence(SizedDemoScene(w, h), kDemoFirstFrame, kSizeFrames, false);
    });
    RunPipeline(state, seq, false);
}

BENCHMARK(BM_PipelineProcess)
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(kDemoFrames - kWarmupFrames);
BENCHMARK(BM_PipelineCore)
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(kDemoFrames - kWarmupFrames);
BENCHMARK(BM_PipelineCoreVsPeople)
    ->Arg(0)->Arg(5)->Arg(10)->Arg(20)
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(kPeopleFrames - kWarmupFrames);
BENCHMARK(BM_PipelineVsImageSize)
    ->Args({376, 240})->Args({752, 480})->Args({1504, 960})
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(kSizeFrames - kWarmupFrames);

}  // namespace
}  // namespace dynobs::bench
