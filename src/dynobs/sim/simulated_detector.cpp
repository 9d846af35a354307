#include "dynobs/sim/simulated_detector.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace dynobs::sim {
namespace {

/// Pixel bounding box and pixel count of one instance id.
struct MaskBox {
    int x0{1 << 30}, y0{1 << 30}, x1{-1}, y1{-1};  ///< inclusive corners
    int pixels{0};
};

/// The bounding boxes of instance ids 1..num_agents (index = id - 1).
std::vector<MaskBox> MaskBoxes(const cv::Mat& instance, size_t num_agents) {
    std::vector<MaskBox> boxes(num_agents);
    for (int y = 0; y < instance.rows; ++y) {
        const std::uint16_t* row = instance.ptr<std::uint16_t>(y);
        for (int x = 0; x < instance.cols; ++x) {
            if (row[x] == 0 || row[x] > num_agents) continue;
            MaskBox& b = boxes[row[x] - 1u];
            b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x);
            b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
            ++b.pixels;
        }
    }
    return boxes;
}

/// One generator per (seed, frame): SplitMix64 finaliser of both, so neighbouring frames and
/// seeds give unrelated streams.
std::mt19937_64 FrameRng(std::uint64_t seed, int frame_index) {
    std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(frame_index);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return std::mt19937_64(z ^ (z >> 31));
}

/// Box from edge coordinates [x0, x1) x [y0, y1), clipped to the image, at least 1 px.
Box2D ClippedBox(double x0, double y0, double x1, double y1, int width, int height) {
    x0 = std::clamp(x0, 0.0, width - 1.0), y0 = std::clamp(y0, 0.0, height - 1.0);
    x1 = std::clamp(x1, x0 + 1.0, double(width)), y1 = std::clamp(y1, y0 + 1.0, double(height));
    Box2D b;
    b.x = float(x0), b.y = float(y0), b.w = float(x1 - x0), b.h = float(y1 - y0);
    return b;
}

/// A person-shaped (width 0.3-0.5 x height) box anywhere inside the image.
Box2D FalseBox(const cv::Size& size, int min_height_px, std::mt19937_64* rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double h_lo = std::min<double>(min_height_px, size.height);
    const double h = h_lo + (size.height - h_lo) * u(*rng);
    const double w = std::min<double>(size.width, h * (0.3 + 0.2 * u(*rng)));
    const double x = (size.width - w) * u(*rng), y = (size.height - h) * u(*rng);
    Box2D b = ClippedBox(x, y, x + w, y + h, size.width, size.height);
    b.score = float(0.4 + 0.4 * u(*rng));
    return b;
}

}  // namespace

std::string Validate(const SimulatedDetectorConfig& c) {
    if (!(c.miss_rate >= 0.0 && c.miss_rate <= 1.0)) return "miss_rate must be in [0, 1]";
    if (!(c.false_positive_rate >= 0.0 && c.false_positive_rate <= 100.0))
        return "false_positive_rate must be in [0, 100] boxes per frame";
    if (!(c.box_noise_px >= 0.0 && c.box_noise_px <= 1000.0))
        return "box_noise_px must be in [0, 1000] px";
    if (c.min_height_px < 1) return "min_height_px must be >= 1";
    if (!(c.min_visible_fraction >= 0.0 && c.min_visible_fraction <= 1.0))
        return "min_visible_fraction must be in [0, 1]";
    return {};
}

std::vector<Box2D> SimulateDetections(const RenderedFrame& frame,
                                      const SimulatedDetectorConfig& config, std::uint64_t seed,
                                      int frame_index) {
    std::mt19937_64 rng = FrameRng(seed, frame_index);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::normal_distribution<double> noise(0.0, 1.0);
    const cv::Size size = frame.instance.size();
    const std::vector<MaskBox> masks = MaskBoxes(frame.instance, frame.agents.size());
    std::vector<Box2D> boxes;
    for (size_t i = 0; i < frame.agents.size(); ++i) {
        // Draw the same numbers for every agent, so that one agent's visibility does not
        // change the errors of the others.
        const double miss = u(rng), score = 0.6 + 0.4 * u(rng);
        double edge[4];
        for (double& e : edge) e = config.box_noise_px * noise(rng);
        const MaskBox& m = masks[i];
        if (frame.agents[i].kind != "person" || m.pixels == 0) continue;
        if (m.y1 - m.y0 + 1 < config.min_height_px) continue;
        if (frame.agents[i].visible_fraction < config.min_visible_fraction) continue;
        if (miss < config.miss_rate) continue;
        Box2D b = ClippedBox(m.x0 + edge[0], m.y0 + edge[1], m.x1 + 1.0 + edge[2],
                             m.y1 + 1.0 + edge[3], size.width, size.height);
        b.score = float(score);
        boxes.push_back(b);
    }
    std::poisson_distribution<int> false_count(config.false_positive_rate);
    const int n = config.false_positive_rate > 0.0 ? false_count(rng) : 0;
    for (int k = 0; k < n; ++k) boxes.push_back(FalseBox(size, config.min_height_px, &rng));
    return boxes;
}

}  // namespace dynobs::sim
