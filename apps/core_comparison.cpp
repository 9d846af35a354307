#include "core_comparison.hpp"

#include <chrono>
#include <deque>

#ifdef DYNOBS_HAVE_PCL
#include "dynobs/baseline/pcl_core.hpp"
#endif

namespace dynobs::cli {

#ifdef DYNOBS_HAVE_PCL
namespace {

using Clock = std::chrono::steady_clock;

template <typename F>
double TimeMs(F&& f) {
    const Clock::time_point start = Clock::now();
    f();
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

bool SameVotes(const std::vector<ClusterVotes>& a, const std::vector<ClusterVotes>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (a[i].num_static != b[i].num_static || a[i].num_dynamic != b[i].num_dynamic ||
            a[i].num_outside_fov != b[i].num_outside_fov || a[i].frame_class != b[i].frame_class)
            return false;
    return true;
}

bool Same(const baseline::CoreResult& a, const baseline::CoreResult& b) {
    return a.clouds.dense == b.clouds.dense && a.clouds.filtered == b.clouds.filtered &&
           a.labels == b.labels && SameVotes(a.votes, b.votes);
}

}  // namespace

bool PclBaselineAvailable() { return true; }

void CompareCores(Pipeline& pipeline, const PipelineConfig& config,
                  const std::vector<StereoFrame>& frames, int stride, CoreComparison& out) {
    const baseline::CoreConfig core{config.filter, config.clustering, config.classification};
    std::deque<ClassifierFrame> history;  // the dynobs core's frames, oldest first
    for (size_t i = 0; i < frames.size(); ++i) {
        const StereoFrame& frame = frames[i];
        CameraCloud cloud = pipeline.GenerateCloud(frame);
        const baseline::CoreFrame input{frame.T_world_camera.cast<float>(), frame.time_s,
                                        std::move(cloud.points), cloud.camera};
        // The newest remembered frame at least delta old, as the pipeline's voting picks it.
        while (history.size() >= 2 &&
               frame.time_s - history[1].time_s >= config.classification.delta_s)
            history.pop_front();
        const bool compare = !history.empty() && i % static_cast<size_t>(stride) == 0 &&
                             frame.time_s - history.front().time_s >= config.classification.delta_s;
        baseline::CoreResult ours, theirs;
        const ClassifierFrame previous = compare ? history.front() : ClassifierFrame{};
        const double ours_ms = TimeMs([&] { ours = baseline::RunDynobsCore(input, previous, core); });
        if (compare) {
            const double pcl_ms = TimeMs([&] { theirs = baseline::RunPclCore(input, previous, core); });
            out.dynobs_ms.push_back(ours_ms);
            out.pcl_ms.push_back(pcl_ms);
            ++out.num_frames;
            out.num_identical += Same(ours, theirs) ? 1 : 0;
        }
        history.push_back(baseline::VotingFrame(input, ours, core));
    }
}

#else

bool PclBaselineAvailable() { return false; }

void CompareCores(Pipeline&, const PipelineConfig&, const std::vector<StereoFrame>&, int,
                  CoreComparison&) {}

#endif

}  // namespace dynobs::cli
