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

RunSummary RunStream(FrameStream& stream, const PipelineConfig& config, const OutputFolder& out,
                     const RecorderOptions& options, const RunLimits& limits,
                     const ResultObserver& observer,
                     std::unique_ptr<DisparitySource> disparity) {
    for (const std::string& m : stream.messages()) std::fprintf(stderr, "dynobs: %s\n", m.c_str());
    RequireStereoFitsImages(config.stereo, stream.camera().width, stream.camera().height,
                            stream.name());
    if (config.odometry.source == "external" && !stream.has_poses())
        throw InputError(stream.name() + ": no poses (poses.txt, tf), and odometry.source is "
                         "external (use stereo or auto to estimate the poses)");
    const std::unique_ptr<Pipeline> pipeline = MakePipeline(config, std::move(disparity));
    RecorderOptions fitted = options;  // the bird's-eye view shows the whole of l_d
    fitted.birds_eye.fov_range_m = config.filter.max_depth_m;
    fitted.birds_eye.extent_m =
        std::max(fitted.birds_eye.extent_m, 2.0 * config.filter.max_depth_m + 2.0);
    RunRecorder recorder(out, fitted);
    const long long frames =
        static_cast<long long>(stream.expected_frames()) * std::max(limits.loops, 1);
    const int total = static_cast<int>(std::min<long long>(frames, limits.max_frames));
    const auto stop_signal = [&] { return limits.stop_signal ? limits.stop_signal->load() : 0; };
    ProgressBar bar("run", total);
    int read = 0, done = 0;
    // A looped pass is later than the one before by the first pass's time span and one mean
    // frame period (1 s for a single frame).
    int pass = 0, first_pass_frames = 0;
    double first_time_s = 0.0, last_time_s = 0.0, loop_s = 0.0;
    const auto start = std::chrono::steady_clock::now();
    // Frame t+1 is read and matched while the core and the writers work on frame t.
    RunPipelined(
        *pipeline,
        [&]() -> std::optional<StereoFrame> {
            if (read >= total || stop_signal() != 0) return std::nullopt;
            std::optional<StereoFrame> frame = stream.Next();
            if (!frame && pass + 1 < limits.loops && first_pass_frames > 0) {
                if (pass == 0) {
                    const double span = last_time_s - first_time_s;
                    loop_s = first_pass_frames < 2 ? 1.0 : span + span / (first_pass_frames - 1);
                }
                ++pass;
                stream.Rewind();
                frame = stream.Next();
            }
            if (!frame) return std::nullopt;
            if (pass == 0) {
                if (first_pass_frames++ == 0) first_time_s = frame->time_s;
                last_time_s = frame->time_s;
            }
            frame->time_s += loop_s * pass;
            ++read;
            return frame;
        },
        [&](const StereoFrame& frame, const FrameResult& result, const FrameTiming& timing) {
            recorder.Add(done++, frame, result, pipeline->cost_grid(), timing);
            if (observer) observer(frame, result, pipeline->cost_grid());
            const double s =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            bar.Update(done, done / s);
        });
    return recorder.Finish(pipeline->cost_grid(), done < total ? stop_signal() : 0,
                           pipeline->ground_fit());
}

RunSummary RunDataset(const std::string& dataset_dir, const PipelineConfig& config,
                      const OutputFolder& out, const RecorderOptions& options,
                      const DatasetOptions& dataset_options, const RunLimits& limits,
                      std::unique_ptr<DisparitySource> disparity) {
    DatasetStream stream(dataset_dir, dataset_options);
    return RunStream(stream, config, out, options, limits, {}, std::move(disparity));
}

}  // namespace dynobs
