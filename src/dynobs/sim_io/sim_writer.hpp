#pragma once
/// Renders a simulated sequence into a dataset folder (docs/dataset-format.md) with its ground
/// truth in DIR/gt/ (docs/scenario-format.md; the formats' constants are in io/ground_truth.hpp):
/// objects.csv (agent states per frame), poses_gt.txt (true camera poses), static_map.ply (the
/// static world sampled on its surfaces) and per frame depth/NNNNNN.png (uint16, millimetres
/// along the left camera z, 0 = none) and instance/NNNNNN.png (uint16, 0 = static world, 1 +
/// agent index); and DIR/detections.csv, the simulated people detector's boxes in the
/// detections-file format (io/detections_csv.hpp).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dynobs/sim/renderer.hpp"
#include "dynobs/sim/simulated_detector.hpp"

namespace dynobs {

/// Called after each rendered frame with (frames done, total).
using ProgressCallback = std::function<void(int, int)>;

/// A frame as WriteSimulation wrote it, for a second writer of the same frames (a bag).
struct WrittenFrame {
    int index{0};
    const sim::RenderedFrame* rendered{nullptr};  ///< images, time, ground truth
    /// The pose written to poses.txt (with the options' pose noise and drift, if any).
    Eigen::Isometry3d T_world_camera{Eigen::Isometry3d::Identity()};
    /// The boxes written to detections.csv for this frame (none when they are not written).
    std::vector<Box2D> detections;
};
/// Called after each written frame, before the progress callback.
using FrameObserver = std::function<void(const WrittenFrame&)>;

/// What WriteSimulation writes besides the images.
struct SimWriterOptions {
    /// Per-frame white noise on the *written* poses.txt (gt/poses_gt.txt stays exact): standard
    /// deviation of each translation axis [m] and of each rotation-vector axis [deg].
    double pose_noise_m{0.0};
    double pose_noise_deg{0.0};
    /// A drift beside it, a random walk (PoseNoise in pose_noise.hpp): after t seconds each
    /// translation axis [m] and rotation-vector axis [deg] has a standard deviation of this
    /// times sqrt(t / 1 s) [m / sqrt(s)], [deg / sqrt(s)]; 0 = none.
    double pose_drift_m_per_sqrt_s{0.0};
    double pose_drift_deg_per_sqrt_s{0.0};
    std::uint64_t noise_seed{1};            ///< seed of the pose noise and of the detector
    double static_map_spacing_m{0.02};      ///< sample spacing of gt/static_map.ply; 0 = no map
    bool write_gt_images{true};             ///< gt/depth and gt/instance PNGs
    bool write_detections{true};            ///< DIR/detections.csv (image = left image file name)
    sim::SimulatedDetectorConfig detector;  ///< error model of those boxes
};
/// Empty string if valid, else a message naming the bad field (detector fields as "detector.x").
std::string Validate(const SimWriterOptions& options);

/// The entries WriteSimulation writes into its folder (docs/dataset-format.md and gt/): an
/// earlier simulation's are replaced, and nothing else there is touched.
const std::vector<std::string>& SimulationEntries();

/// Writes every frame of `sim` to `dir`, telling `observer` (if set) each; returns the
/// rendering rate [stereo frames / s].
double WriteSimulation(const sim::Simulator& sim, const std::string& dir,
                       const SimWriterOptions& options, const ProgressCallback& progress = {},
                       const FrameObserver& observer = {});
/// The same with default options.
double WriteSimulation(const sim::Simulator& sim, const std::string& dir,
                       const ProgressCallback& progress = {});

/// A documentation picture of frame `frame_index`, half the image size: the left image with the
/// agents' instance masks tinted (person red, object blue) beside a bird's-eye view of the
/// ground truth (static boxes grey, agent paths thin, agents dots, the camera and its field of
/// view green), north = world +x up.
cv::Mat ScenarioPreview(const sim::Simulator& sim, int frame_index);

/// Writes points as a binary little-endian PLY (float x y z); InputError if it cannot write.
void WritePointsPly(const std::string& path, const std::vector<Eigen::Vector3f>& points);

}  // namespace dynobs
