#include "dynobs/baseline/core_comparison.hpp"

#include <chrono>

#include "dynobs/baseline/pcl_core.hpp"
#include "dynobs/core/voting_history.hpp"

namespace dynobs::baseline {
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

bool Same(const CoreResult& a, const CoreResult& b) {
    return a.clouds.dense == b.clouds.dense && a.clouds.filtered == b.clouds.filtered &&
           a.labels == b.labels && SameVotes(a.votes, b.votes);
}

}  // namespace

void CompareCores(const PipelineConfig& config, const std::vector<StereoFrame>& frames,
                  CoreComparison& out) {
    Pipeline pipeline(config);  // stereo only: GenerateCloud
    const CoreConfig core{config.filter, config.clustering, config.classification};
    VotingHistory history(config.classification.delta_s);  // the dynobs core's frames
    const ClassifierFrame none;
    for (size_t i = 0; i < frames.size(); ++i) {
        const StereoFrame& frame = frames[i];
        CameraCloud cloud = pipeline.GenerateCloud(frame);
        const CoreFrame input{frame.T_world_camera.cast<float>(), frame.time_s,
                              std::move(cloud.points), cloud.camera};
        // The voting frame as the pipeline picks it.
        const ClassifierFrame* chosen = history.Select(frame.time_s);
        const bool compare =
            chosen != nullptr && i % static_cast<size_t>(kCoreComparisonStride) == 0;
        const ClassifierFrame& previous = compare ? *chosen : none;
        CoreResult ours, theirs;
        const double ours_ms = TimeMs([&] { ours = RunDynobsCore(input, previous, core); });
        if (compare) {
            const double pcl_ms = TimeMs([&] { theirs = RunPclCore(input, previous, core); });
            out.dynobs_ms.push_back(ours_ms);
            out.other_ms.push_back(pcl_ms);
            ++out.num_frames;
            out.num_identical += Same(ours, theirs) ? 1 : 0;
        }
        history.Remember(VotingFrame(input, ours, core));
    }
}

}  // namespace dynobs::baseline
