#pragma once
/// Realistic inputs for the benchmarks, built once per process: frames rendered by the stereo
/// simulator, their SGBM disparities, and the intermediate products of every pipeline stage at
/// one frame of sim::DemoScene() (a person crossing 3.5 m ahead, t = 2.4 s).
#include <vector>

#include <opencv2/core.hpp>

#include "dynobs/core/motion_classifier.hpp"
#include "dynobs/pipeline/pipeline.hpp"
#include "dynobs/sim/scene.hpp"

/// Registers a benchmark reporting wall-clock milliseconds (the pipeline's threads count too).
#define DYNOBS_BENCH(name) BENCHMARK(name)->Unit(benchmark::kMillisecond)->UseRealTime()

namespace dynobs::bench {

/// One pre-rendered frame (no ground truth) and, when requested, its SGBM + WLS disparity.
struct Frame {
    StereoFrame stereo;
    DisparityImage disparity;
};

/// Consecutive frames of one scene; the first `warmup` fill the pipeline's voting history.
struct Sequence {
    PinholeCamera camera;
    std::vector<Frame> frames;
};

/// Renders frames first .. first + count - 1 of `scene` (seed 7), with disparities if asked.
Sequence RenderSequence(const sim::Scene& scene, int first, int count, bool with_disparity);

/// Replays a precomputed disparity, so that Process() times everything but the matching.
class PrecomputedDisparity final : public DisparitySource {
public:
    explicit PrecomputedDisparity(const StereoConfig& config) : factor_(config.downsample_factor) {}
    void Set(const DisparityImage* disparity) { disparity_ = disparity; }
    /// A copy, as SgbmDisparity returns a fresh image (about 0.1 ms at 376x240).
    DisparityImage Compute(const cv::Mat&, const cv::Mat&) override { return *disparity_; }
    PinholeCamera CameraAt(const PinholeCamera& camera) const override {
        return camera.Downsampled(factor_);
    }

private:
    int factor_;
    const DisparityImage* disparity_{nullptr};
};

/// Every stage's input at frame kModuleFrame of DemoScene(), as Pipeline::Process builds it.
struct ModuleInputs {
    PipelineConfig config;
    cv::Mat left, right;         ///< 752x480 rectified grey pair
    PinholeCamera camera_d;      ///< camera at the disparity resolution (376x240)
    Eigen::Isometry3f T_world_camera{Eigen::Isometry3f::Identity()};
    DisparityImage disparity;    ///< SGBM 3-way + WLS at downsample 2
    Cloud points_camera;         ///< DisparityToCloud
    Cloud dense;                 ///< h^d (cropped, world frame)
    Cloud voxels;                ///< VoxelFilter(h^d)
    Cloud filtered;              ///< h^s = RadiusOutlierRemoval(voxels)
    std::vector<Cluster> clusters;  ///< the pipeline's clusters of this frame
    std::vector<int> track_ids;     ///< one per cluster
    ClassifierFrame current;        ///< as at voting time (no track ids yet)
    ClassifierFrame previous;       ///< the frame 0.4 s earlier, track ids filled in
    Cloud static_points, uncertain_points, clearing;  ///< cost-grid inputs by class
    std::vector<DynamicObstacle> dynamic;
    Eigen::Vector3f sensor_world{Eigen::Vector3f::Zero()};
};

inline constexpr int kDemoFirstFrame = 20;   ///< t = 1.0 s: the person starts walking
inline constexpr int kDemoFrames = 60;       ///< t = 1.0 .. 3.95 s
inline constexpr int kWarmupFrames = 10;     ///< 0.5 s > delta = 0.4 s: voting is active after
inline constexpr int kModuleFrame = 48;      ///< t = 2.4 s
inline constexpr int kPreviousFrame = 40;    ///< t = 2.0 s = kModuleFrame - delta

/// DemoScene() frames kDemoFirstFrame.. with disparities (752x480), built on first use.
const Sequence& DemoSequence();
/// The module inputs, built on first use from DemoSequence().
const ModuleInputs& DemoInputs();

/// DemoScene() with its person replaced by `num_people` people walking back and forth across
/// the room 2.0-4.6 m ahead of the camera's start, at 0.9-1.2 m/s.
sim::Scene PeopleScene(int num_people);
/// DemoScene() rendered by a rig of the given size (same 90 deg field of view).
sim::Scene SizedDemoScene(int width, int height);

}  // namespace dynobs::bench
