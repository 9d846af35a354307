#pragma once
/// Shading model of the renderer at one surface hit: Lambert under a far light plus ambient,
/// a Phong highlight of point lights on specular surfaces (view-dependent, so it differs between
/// the two cameras as on a shiny floor), and emission (a bright window). Inline: runs per pixel.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "dynobs/sim/procedural.hpp"
#include "dynobs/sim/ray_hits.hpp"

namespace dynobs::sim {

/// Frame-wide lighting constants.
struct Lighting {
    float gain;             ///< grey level of white facing the light, times the exposure factor
    float ambient;          ///< ambient share [0..1]
    Eigen::Vector3f light;  ///< unit direction towards the far light, world
    std::vector<Eigen::Vector3f> points;  ///< point lights of the highlights, world [m]
};

/// Grey level (before noise) of the hit `f` (world normal, unit or not) at world point x, seen
/// along the world ray `dir` at depth t; inv_fx = 1 / fx converts depth to a pixel footprint.
inline float Shade(const Lighting& l, const TextureParams& tex, SurfacePoint f,
                   const Eigen::Vector3f& x, const Eigen::Vector3f& dir, float t, float inv_fx) {
    const Eigen::Vector3f view = -dir / std::sqrt(dir.squaredNorm());
    f.normal /= std::sqrt(f.normal.squaredNorm());
    if (f.normal.dot(view) < 0.f) f.normal = -f.normal;  // the side facing the camera
    const float cos_view = f.normal.dot(view);
    // Pixel footprint on the surface, widened by the view angle (geometric mean of both axes).
    const float footprint = t * inv_fx / std::sqrt(std::max(cos_view, 0.05f));
    const float lambert = std::max(0.f, f.normal.dot(l.light));
    float grey = l.gain * Reflectance(tex, f.s, f.t, f.face, footprint) *
                 (l.ambient + (1.f - l.ambient) * lambert);
    if (tex.specular > 0.f) {
        float highlight = 0.f;
        for (const Eigen::Vector3f& p : l.points) {
            const Eigen::Vector3f to_light = (p - x).normalized();
            const Eigen::Vector3f mirrored = 2.f * f.normal.dot(to_light) * f.normal - to_light;
            highlight += std::pow(std::max(0.f, mirrored.dot(view)), tex.specular_exponent);
        }
        grey += l.gain * tex.specular * highlight;
    }
    return grey + l.gain * tex.emission;
}

}  // namespace dynobs::sim
