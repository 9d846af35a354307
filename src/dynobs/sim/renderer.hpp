#pragma once
/// Ray-casting renderer of the stereo simulator: renders the rectified pair of a Scene directly
/// (analytic ray-plane, -box, -ellipsoid, -capsule and -cylinder hits, Lambert shading, seeded
/// Gaussian sensor noise) with exact depth, instance masks and agent ground truth. Per frame each
/// primitive's bounding box is projected (clipped at the near plane) to a pixel rectangle and a
/// nearest depth, so a pixel only tests the primitives that can cover it and are nearer than
/// its best hit; ray directions are precomputed per row and column.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "dynobs/sim/scene.hpp"

namespace dynobs::sim {

/// Sensor and shading model. Grey = g * reflectance * (ambient + (1 - ambient) * max(0, n.l))
/// + g * (specular highlight + emission) + N(0, noise_sigma^2), g = gain * ExposureAt(t); apart
/// from the highlights the same radiance reaches both cameras (Lambertian surfaces).
struct RenderConfig {
    int num_threads{2};       ///< worker threads per frame, interleaved rows (1 = inline)
    double noise_sigma{2.0};  ///< per-pixel Gaussian sensor noise [grey levels]
    double ambient{0.35};     ///< ambient share of the light [0..1]
    double gain{235.0};       ///< grey level of a white surface facing the light [0..255]
    double sky_grey{190.0};   ///< grey level where no surface is hit [0..255]
    /// Direction towards the (infinitely far) light, world frame; normalised when rendering.
    Eigen::Vector3d light_dir_world{-0.5, -0.3, 1.0};
    /// Motion blur: 1 = off, else the images are the mean of this many (odd) renders spread
    /// evenly over shutter_s around the frame time; depth, instance and agents stay exact.
    int motion_blur_samples{1};
    double shutter_s{0.02};  ///< exposure time of the blurred images [s]
};
/// Empty string if valid, else a message naming the bad field.
std::string Validate(const RenderConfig& config);

/// One rendered stereo frame with its ground truth.
struct RenderedFrame {
    double time_s{0.0};
    cv::Mat left, right;  ///< rectified grey images, CV_8UC1
    cv::Mat depth;        ///< CV_32F metres along z of the left camera, 0 = sky / none
    cv::Mat instance;     ///< CV_16U per left pixel: 0 = static world, 1 + agent index
    Eigen::Isometry3d T_world_camera{Eigen::Isometry3d::Identity()};  ///< left camera
    std::vector<AgentState> agents;  ///< one per Scene::agents entry, same order
};

/// Renders frames of a scene on demand; Render() is const and deterministic: the same seed gives
/// identical images for any thread count, another seed other textures and noise.
class Simulator {
public:
    /// `scene` and `config` must be valid (see Validate).
    Simulator(Scene scene, std::uint64_t seed, RenderConfig config = {});
    int num_frames() const;
    double frame_rate_hz() const;
    /// The rectified left camera (the right one is baseline_m along its +x axis).
    PinholeCamera camera() const;
    const Scene& scene() const { return scene_; }
    /// Frame at t = frame_index / frame_rate_hz (any index >= 0; the sequence has num_frames()).
    RenderedFrame Render(int frame_index) const;

private:
    /// One unblurred render of the scene at time_s with frame_index's sensor noise.
    RenderedFrame RenderAt(double time_s, int frame_index) const;
    Scene scene_;
    std::uint64_t seed_;
    RenderConfig config_;
};

}  // namespace dynobs::sim
