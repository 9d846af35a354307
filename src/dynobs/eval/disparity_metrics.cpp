#include "dynobs/eval/disparity_metrics.hpp"

#include <cassert>
#include <cmath>

namespace dynobs {
namespace {

bool Valid(float d) { return std::isfinite(d) && d > 0.f; }

std::optional<double> Ratio(long long numerator, long long denominator) {
    if (denominator == 0) return std::nullopt;
    return static_cast<double>(numerator) / static_cast<double>(denominator);
}

}  // namespace

DisparityMetrics EvaluateDisparity(const DisparityImage& estimate, const DisparityImage& gt) {
    const bool same_size = estimate.width == gt.width && estimate.height == gt.height &&
                           estimate.values.size() == gt.values.size();
    assert(same_size && "EvaluateDisparity: estimate and ground truth differ in size");
    DisparityMetrics m;
    if (!same_size) return m;
    long long bad[3] = {0, 0, 0};
    double abs_sum = 0.0;
    for (size_t i = 0; i < gt.values.size(); ++i) {
        if (!Valid(gt.values[i])) continue;
        ++m.num_gt_valid;
        if (!Valid(estimate.values[i])) continue;
        ++m.num_estimated;
        const double error = std::abs(static_cast<double>(estimate.values[i]) - gt.values[i]);
        abs_sum += error;
        for (int t = 0; t < 3; ++t) bad[t] += error > t + 1.0 ? 1 : 0;
    }
    m.bad1 = Ratio(bad[0], m.num_estimated);
    m.bad2 = Ratio(bad[1], m.num_estimated);
    m.bad3 = Ratio(bad[2], m.num_estimated);
    if (m.num_estimated > 0) m.mae_px = abs_sum / m.num_estimated;
    m.density = Ratio(m.num_estimated, m.num_gt_valid);
    return m;
}

DisparityImage UpsampleDisparity(const DisparityImage& disparity, int factor, int width,
                                 int height) {
    assert(factor >= 1 && width >= 0 && height >= 0);
    DisparityImage out;
    out.width = width;
    out.height = height;
    out.values.assign(static_cast<size_t>(width) * static_cast<size_t>(height), 0.f);
    for (int v = 0; v < height; ++v)
        for (int u = 0; u < width; ++u) {
            const int us = u / factor, vs = v / factor;
            if (us >= disparity.width || vs >= disparity.height) continue;
            const float d = disparity.at(us, vs);
            out.values[static_cast<size_t>(v) * static_cast<size_t>(width) +
                       static_cast<size_t>(u)] = Valid(d) ? d * static_cast<float>(factor) : 0.f;
        }
    return out;
}

}  // namespace dynobs
