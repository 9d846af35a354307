#pragma once
/// Runs the whole pipeline over a simulated scene and scores it against the scene's ground
/// truth; shared by test_pipeline (ground-truth disparity) and test_end_to_end (SGBM).
#include <algorithm>
#include <limits>
#include <map>
#include <memory>
#include <set>

#include <opencv2/core.hpp>

#include "dynobs/core/stereo.hpp"
#include "dynobs/pipeline/pipeline.hpp"
#include "dynobs/sim/renderer.hpp"
#include "scene_frames.hpp"

namespace dynobs::test {

/// A disparity source that converts the simulator's rendered depth: perfect stereo.
class RenderedDepthDisparity final : public DisparitySource {
public:
    void SetDepth(const cv::Mat& depth, const PinholeCamera& camera) {
        depth_ = depth;
        camera_ = camera;
    }
    DisparityImage Compute(const cv::Mat&, const cv::Mat&) override {
        return DisparityFromDepth(depth_, camera_);
    }
    PinholeCamera CameraAt(const PinholeCamera& camera) const override { return camera; }

private:
    cv::Mat depth_;
    PinholeCamera camera_;
};

struct ObjectScore {
    int frames_scored{0};        ///< frames where the agent was visible and in range
    int frames_dynamic{0};       ///< of those, frames with a moving object within 0.5 m
    std::set<int> track_ids;     ///< moving track ids matched to the agent
    /// |estimated - true| velocity of the matched track in the scored frames of the last half.
    std::vector<double> velocity_errors_mps;
    /// Summed estimated and true velocities over those frames.
    Eigen::Vector2d velocity_sum{Eigen::Vector2d::Zero()}, true_velocity_sum{Eigen::Vector2d::Zero()};
    /// |mean estimated - mean true velocity| over the scored frames of the last half.
    double MeanVelocityError() const {
        if (velocity_errors_mps.empty()) return std::numeric_limits<double>::infinity();
        return (velocity_sum - true_velocity_sum).norm() / static_cast<double>(velocity_errors_mps.size());
    }
    double MedianVelocityError() const {
        if (velocity_errors_mps.empty()) return std::numeric_limits<double>::infinity();
        std::vector<double> v = velocity_errors_mps;
        std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
        return v[v.size() / 2];
    }
    double MaxVelocityError() const {
        return velocity_errors_mps.empty()
                   ? std::numeric_limits<double>::infinity()
                   : *std::max_element(velocity_errors_mps.begin(), velocity_errors_mps.end());
    }
};

struct SceneScore {
    std::map<int, ObjectScore> agents;  ///< by agent id
    std::set<int> stray_dynamic_tracks;  ///< moving tracks never matched to an agent
    int static_box_frames{0};            ///< frames with a cluster at the static box
    int static_box_static{0};            ///< of those, classified static
};

/// Runs the frames of a simulation through a pipeline. With `gt_disparity` the depth image
/// replaces stereo. `static_box` is the world x-y of a static object whose cluster must be
/// static. Frames before warmup_s are processed but not scored (voting needs delta, the class tau).
inline SceneScore RunScene(const SceneFrames& frames, PipelineConfig config, bool gt_disparity,
                           const Eigen::Vector2d& static_box, double warmup_s) {
    auto* gt = gt_disparity ? new RenderedDepthDisparity : nullptr;
    Pipeline pipeline(config, std::unique_ptr<DisparitySource>(gt));
    SceneScore score;
    const sim::Simulator& sim = frames.sim();
    const PinholeCamera camera = sim.camera();
    for (int i = 0; i < sim.num_frames(); ++i) {
        const sim::RenderedFrame f = frames.Render(i);
        if (gt) gt->SetDepth(f.depth, camera);
        StereoFrame frame{f.time_s, f.left, f.right, camera, f.T_world_camera, true, {}, ""};
        const FrameResult r = pipeline.Process(frame);
        if (f.time_s < warmup_s) continue;
        const bool late = i >= sim.num_frames() / 2;
        for (const sim::AgentState& a : f.agents) {
            const Eigen::Vector3d p_cam = f.T_world_camera.inverse() * a.position;
            if (!a.in_fov || a.visible_fraction < 0.5 || p_cam.z() > config.filter.max_depth_m)
                continue;
            ObjectScore& s = score.agents[a.id];
            ++s.frames_scored;
            for (const TrackedObject& o : r.objects) {
                if (!IsMoving(o.object_class)) continue;
                if ((o.filtered_position - a.position.head<2>()).norm() > 0.5) continue;
                ++s.frames_dynamic;
                s.track_ids.insert(o.track_id);
                if (late) {
                    s.velocity_errors_mps.push_back((o.velocity - a.velocity).norm());
                    s.velocity_sum += o.velocity;
                    s.true_velocity_sum += a.velocity;
                }
                break;
            }
        }
        for (const TrackedObject& o : r.objects) {
            if (IsMoving(o.object_class)) score.stray_dynamic_tracks.insert(o.track_id);
            if ((o.cluster.centroid.head<2>().cast<double>() - static_box).norm() < 0.4) {
                ++score.static_box_frames;
                score.static_box_static += o.object_class == ObjectClass::kStatic;
            }
        }
    }
    for (const auto& [id, agent] : score.agents)
        for (const int t : agent.track_ids) score.stray_dynamic_tracks.erase(t);
    return score;
}

}  // namespace dynobs::test
