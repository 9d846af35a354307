#pragma once
/// Synthetic data generators shared by the tests (seeded, no files).
#include <random>

#include "dynobs/core/types.hpp"

namespace dynobs::test {

/// n points normally distributed around `center` with standard deviation sigma_m, seeded.
inline Cloud MakeBlob(const Eigen::Vector3f& center, int n, float sigma_m, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<float> g(0.f, sigma_m);
    Cloud points(static_cast<size_t>(n));
    for (auto& p : points) p = center + Eigen::Vector3f(g(rng), g(rng), g(rng));
    return points;
}

/// n points uniformly distributed in the cube [lo, hi]^3, seeded.
inline Cloud RandomCloud(int n, float lo, float hi, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(lo, hi);
    Cloud points(static_cast<size_t>(n));
    for (auto& p : points) p = {u(rng), u(rng), u(rng)};
    return points;
}

/// Points on a regular grid of spacing_m covering [x0, x1] x [y0, y1] at height z.
inline Cloud MakeHorizontalPatch(float x0, float x1, float y0, float y1, float z, float spacing_m) {
    Cloud points;
    for (float x = x0; x <= x1 + 1e-6f; x += spacing_m)
        for (float y = y0; y <= y1 + 1e-6f; y += spacing_m) points.emplace_back(x, y, z);
    return points;
}

/// Appends b to a.
inline Cloud Concat(Cloud a, const Cloud& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

}  // namespace dynobs::test
