#pragma once
/// Hash-based procedural patterns of the simulator: the surface textures (multi-octave value
/// noise in surface coordinates, so they move with their object and match between the two
/// cameras) and the per-pixel sensor noise. No global state: the seed fixes every value.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "dynobs/sim/scene.hpp"

namespace dynobs::sim {

/// 32-bit integer hash (lowbias32).
inline std::uint32_t Mix(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}
/// The top 24 bits of a hash as a uniform number in [0, 1).
inline float Unit(std::uint32_t h) { return static_cast<float>(h >> 8) * (1.f / 16777216.f); }

/// Bilinear value noise in [0, 1): uniform values on the integer lattice, smoothstep weights.
inline float ValueNoise(float x, float y, std::uint32_t seed) {
    const float fx = std::floor(x), fy = std::floor(y);
    const std::uint32_t key = static_cast<std::uint32_t>(static_cast<int>(fx)) * 0x8da6b343u +
                              static_cast<std::uint32_t>(static_cast<int>(fy)) * 0xd8163841u + seed;
    float tx = x - fx, ty = y - fy;
    tx = tx * tx * (3.f - 2.f * tx);
    ty = ty * ty * (3.f - 2.f * ty);
    const float a = Unit(Mix(key)), b = Unit(Mix(key + 0x8da6b343u));
    const float c = Unit(Mix(key + 0xd8163841u)), d = Unit(Mix(key + 0x8da6b343u + 0xd8163841u));
    return a + (b - a) * tx + (c - a) * ty + (a - b - c + d) * tx * ty;
}

/// A Texture ready to evaluate. `norm` scales the octave sum to a standard deviation of 0.5.
struct TextureParams {
    float albedo, contrast, cell_m, norm;
    int octaves;
    std::uint32_t seed;
    float specular, specular_exponent, emission;
};
inline TextureParams PrepareTexture(const Texture& t, std::uint32_t sim_seed) {
    // 0.429: standard deviation of 2 ValueNoise - 1 (uniform corners, smoothstep weights).
    const float norm = 0.5f / (0.429f * std::sqrt(static_cast<float>(t.octaves)));
    return {static_cast<float>(t.albedo),
            static_cast<float>(t.contrast),
            static_cast<float>(t.cell_m),
            norm,
            t.octaves,
            Mix(t.seed ^ Mix(sim_seed)),
            static_cast<float>(t.specular),
            static_cast<float>(t.specular_exponent),
            static_cast<float>(t.emission)};
}

/// Reflectance in [0.02, 1] at surface coordinates (s, t) [m] of face `face`. Octaves whose
/// cells are smaller than two pixel footprints fade out (fully gone at one footprint), so far
/// surfaces turn smooth instead of aliasing.
inline float Reflectance(const TextureParams& tp, float s, float t, std::uint32_t face,
                         float footprint_m) {
    float sum = 0.f, cell = tp.cell_m;
    for (int o = 0; o < tp.octaves; ++o, cell *= 2.f) {
        const float w = std::clamp(cell / footprint_m - 1.f, 0.f, 1.f);
        const std::uint32_t seed =
            tp.seed + face * 0x632be5abu + static_cast<std::uint32_t>(o) * 0x9e3779b9u;
        if (w > 0.f) sum += w * (2.f * ValueNoise(s / cell, t / cell, seed) - 1.f);
    }
    return std::clamp(tp.albedo + tp.contrast * tp.norm * sum, 0.02f, 1.f);
}

/// Approximately standard normal (Irwin-Hall sum of four uniforms, |value| <= 3.46).
inline float Gaussian(std::uint32_t key) {
    const std::uint32_t a = Mix(key), b = Mix(a ^ 0x5bd1e995u);
    const float sum = static_cast<float>((a & 0xffffu) + (a >> 16) + (b & 0xffffu) + (b >> 16));
    return (sum * (1.f / 65536.f) - 2.f) * 1.7320508f;
}

}  // namespace dynobs::sim
