/// The Simulator's frame-level logic: validation at construction and motion blur (the mean of
/// sub-frame renders); the per-frame ray casting is RenderAt in renderer.cpp.
#include <cassert>
#include <utility>

#include "dynobs/core/config_error.hpp"
#include "dynobs/sim/renderer.hpp"

namespace dynobs::sim {

Simulator::Simulator(Scene scene, std::uint64_t seed, RenderConfig config)
    : scene_(std::move(scene)), seed_(seed), config_(std::move(config)) {
    ThrowIfInvalid("scene", Validate(scene_));
    ThrowIfInvalid("render", Validate(config_));
}

int Simulator::num_frames() const { return scene_.num_frames(); }
double Simulator::frame_rate_hz() const { return scene_.rig.frame_rate_hz; }
PinholeCamera Simulator::camera() const { return scene_.rig.LeftCamera(); }

RenderedFrame Simulator::Render(int frame_index) const {
    const double time_s = frame_index / frame_rate_hz();
    const int n = config_.motion_blur_samples;
    RenderedFrame out = RenderAt(time_s, frame_index);  // the middle sample: exact ground truth
    if (n == 1) return out;
    // Motion blur: the mean of n renders spread evenly over the shutter time; every sample has
    // the frame's noise, so the mean keeps its sigma.
    cv::Mat left_sum, right_sum;
    out.left.convertTo(left_sum, CV_32F);
    out.right.convertTo(right_sum, CV_32F);
    for (int k = 0; k < n; ++k) {
        if (2 * k + 1 == n) continue;
        const double dt = config_.shutter_s * (double(k) / (n - 1) - 0.5);
        const RenderedFrame sample = RenderAt(time_s + dt, frame_index);
        cv::Mat l, r;
        sample.left.convertTo(l, CV_32F);
        sample.right.convertTo(r, CV_32F);
        left_sum += l;
        right_sum += r;
    }
    left_sum.convertTo(out.left, CV_8U, 1.0 / n);
    right_sum.convertTo(out.right, CV_8U, 1.0 / n);
    return out;
}

}  // namespace dynobs::sim
