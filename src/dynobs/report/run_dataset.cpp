#include "dynobs/report/run_dataset.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include <unistd.h>

#include "dynobs/io/detector_factory.hpp"
#include "dynobs/io/errors.hpp"
#include "dynobs/pipeline/pipelined_runner.hpp"

namespace dynobs {

ProgressBar::ProgressBar(const char* label, int total)
    : label_(label), total_(total), tty_(isatty(fileno(stderr)) != 0) {}

void ProgressBar::Update(int done, double hz) {
    const int decile = total_ > 0 ? 10 * done / total_ : 10;
    if (!tty_ && decile == last_decile_ && done != total_) return;
    last_decile_ = decile;
    constexpr int kWidth = 30;
    const int filled = total_ > 0 ? kWidth * done / total_ : kWidth;
    std::fprintf(stderr, "%s%-7s [%s%s] %d/%d frames %6.1f Hz%s", tty_ ? "\r" : "", label_,
                 std::string(static_cast<size_t>(filled), '#').c_str(),
                 std::string(static_cast<size_t>(kWidth - filled), '.').c_str(), done, total_, hz,
                 tty_ && done != total_ ? "" : "\n");
}

namespace {

/// How much later each pass of a looped run starts than the one before: the dataset's time
/// span and one mean frame period (1 s for a single frame) [s].
double LoopDuration(const StereoDataset& dataset) {
    const size_t n = dataset.size();
    if (n < 2) return 1.0;
    const double span = dataset.time_s(n - 1) - dataset.time_s(0);
    return span + span / static_cast<double>(n - 1);
}

}  // namespace

RunSummary RunDataset(const std::string& dataset_dir, const PipelineConfig& config,
                      const OutputFolder& out, const RecorderOptions& options,
                      const DatasetOptions& dataset_options, const RunLimits& limits) {
    const StereoDataset dataset = StereoDataset::Open(dataset_dir, dataset_options);
    for (const std::string& m : dataset.messages()) std::fprintf(stderr, "dynobs: %s\n", m.c_str());
    RequireStereoFitsImages(config.stereo, dataset.camera().width, dataset.camera().height,
                            dataset_dir);
    if (config.odometry.source == "external" && !dataset.has_poses())
        throw InputError(dataset_dir + ": no poses.txt, and odometry.source is external (use "
                         "stereo or auto to estimate the poses)");
    const std::unique_ptr<Pipeline> pipeline = MakePipeline(config);
    RecorderOptions fitted = options;  // the bird's-eye view shows the whole of l_d
    fitted.birds_eye.fov_range_m = config.filter.max_depth_m;
    fitted.birds_eye.extent_m =
        std::max(fitted.birds_eye.extent_m, 2.0 * config.filter.max_depth_m + 2.0);
    RunRecorder recorder(out, fitted);
    const long long frames = static_cast<long long>(dataset.size()) * std::max(limits.loops, 1);
    const int total = static_cast<int>(std::min<long long>(frames, limits.max_frames));
    const double loop_s = LoopDuration(dataset);
    const auto stop_signal = [&] { return limits.stop_signal ? limits.stop_signal->load() : 0; };
    ProgressBar bar("run", total);
    int read = 0, done = 0;
    const auto start = std::chrono::steady_clock::now();
    // Frame t+1 is read and matched while the core and the writers work on frame t.
    RunPipelined(
        *pipeline,
        [&]() -> std::optional<StereoFrame> {
            if (read >= total || stop_signal() != 0) return std::nullopt;
            const size_t n = static_cast<size_t>(read++);
            StereoFrame frame = dataset.Frame(n % dataset.size());
            frame.time_s += loop_s * static_cast<double>(n / dataset.size());
            return frame;
        },
        [&](const StereoFrame& frame, const FrameResult& result, const FrameTiming& timing) {
            recorder.Add(done++, frame, result, pipeline->cost_grid(), timing);
            const double s =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            bar.Update(done, done / s);
        });
    return recorder.Finish(pipeline->cost_grid(), done < total ? stop_signal() : 0,
                           pipeline->ground_fit());
}

}  // namespace dynobs
