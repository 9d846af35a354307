#pragma once
/// Analytic ray-primitive intersections in the primitive's own frame (centred; capsule and
/// cylinder axis along z) for the ray o + t d, d not necessarily unit: each returns the smallest
/// t > t_min on the surface, or infinity. Plus the surface normal and texture coordinates at a
/// hit. Inline: they run per pixel and per primitive.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "dynobs/core/types.hpp"

namespace dynobs::sim {

inline constexpr float kNoHit = std::numeric_limits<float>::infinity();

/// The first of the two sorted crossings t0 <= t1 that lies beyond t_min.
inline float FirstAhead(float t0, float t1, float t_min) {
    return t0 > t_min ? t0 : (t1 > t_min ? t1 : kNoHit);
}

/// 1 / d with exact zeros nudged, so that the slab products never see 0 * inf.
inline Eigen::Vector3f SafeInverse(Eigen::Vector3f d) {
    for (int k = 0; k < 3; ++k)
        if (d[k] == 0.f) d[k] = 1e-30f;
    return d.cwiseInverse();
}

/// Slab test of the box |x_k| <= h_k, from lo = -h - o and hi = h - o (fixed for a camera) and
/// inv = SafeInverse(d).
inline float HitBox(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                    const Eigen::Vector3f& inv, float t_min) {
    const Eigen::Array3f a = lo.array() * inv.array(), b = hi.array() * inv.array();
    const float t0 = a.min(b).maxCoeff(), t1 = a.max(b).minCoeff();
    return t0 <= t1 ? FirstAhead(t0, t1, t_min) : kNoHit;
}

/// Sphere of radius r at the origin (an ellipsoid once its frame is scaled to the unit sphere).
inline float HitSphere(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float r, float t_min) {
    const float a = d.squaredNorm(), b = o.dot(d), c = o.squaredNorm() - r * r;
    const float disc = b * b - a * c;
    if (disc < 0.f) return kNoHit;
    const float sq = std::sqrt(disc);
    return FirstAhead((-b - sq) / a, (-b + sq) / a, t_min);
}

/// Entry into the infinite tube x^2 + y^2 <= r^2 when it lies within |z| <= hl. `missed` is set
/// when the ray misses the whole tube, and so everything inside it.
inline float HitTube(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float r, float hl,
                     float t_min, bool* missed) {
    const float a = d.x() * d.x() + d.y() * d.y();
    const float c = o.x() * o.x() + o.y() * o.y() - r * r;
    *missed = a < 1e-12f && c > 0.f;
    if (a < 1e-12f) return kNoHit;  // parallel to the axis: only the ends can be hit
    const float b = o.x() * d.x() + o.y() * d.y(), disc = b * b - a * c;
    *missed = disc < 0.f;
    if (*missed) return kNoHit;
    const float t = (-b - std::sqrt(disc)) / a;
    return t > t_min && std::abs(o.z() + t * d.z()) <= hl ? t : kNoHit;
}

/// Capsule: the segment z in [-hl, hl] swept by a sphere of radius r.
inline float HitCapsule(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float r, float hl,
                        float t_min) {
    bool missed = false;
    const float body = HitTube(o, d, r, hl, t_min, &missed);
    if (missed || body < kNoHit) return body;  // a tube entry within the segment is the first hit
    const Eigen::Vector3f offset(0.f, 0.f, hl);
    return std::min(HitSphere(o - offset, d, r, t_min), HitSphere(o + offset, d, r, t_min));
}

/// Cylinder of radius r and height 2 hl with flat caps.
inline float HitCylinder(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float r, float hl,
                         float t_min) {
    bool missed = false;
    float best = HitTube(o, d, r, hl, t_min, &missed);
    if (missed || std::abs(d.z()) < 1e-12f) return best;
    for (const float z : {-hl, hl}) {
        const float t = (z - o.z()) / d.z();
        const Eigen::Vector3f p = o + t * d;
        if (t > t_min && t < best && p.x() * p.x() + p.y() * p.y() <= r * r) best = t;
    }
    return best;
}

/// Unnormalised local normal and surface coordinates [m] of a hit; `face` picks the pattern.
struct SurfacePoint {
    Eigen::Vector3f normal;
    float s, t;
    std::uint32_t face;
};

/// Box |x_k| <= h_k at surface point q: the face of the largest |q_k| / h_k.
inline SurfacePoint BoxSurface(const Eigen::Vector3f& q, const Eigen::Vector3f& h) {
    int k = 0;
    q.cwiseQuotient(h).cwiseAbs().maxCoeff(&k);
    Eigen::Vector3f n = Eigen::Vector3f::Zero();
    n[k] = q[k] > 0.f ? 1.f : -1.f;
    return {n, q[(k + 1) % 3], q[(k + 2) % 3], static_cast<std::uint32_t>(2 * k + (q[k] > 0.f))};
}

/// Ellipsoid with radii r at q_unit = (surface point) / r; coordinates (azimuth arc, height).
inline SurfacePoint EllipsoidSurface(const Eigen::Vector3f& q_unit, const Eigen::Vector3f& r) {
    const float around = std::atan2(q_unit.y(), q_unit.x());
    // Gradient of |x / r|^2 at x = q_unit * r.
    return {q_unit.cwiseQuotient(r), around * 0.5f * (r.x() + r.y()), q_unit.z() * r.z(), 0u};
}

/// Capsule (r, hl), or flat-capped cylinder (r, hl) when `flat_caps`; the side is unrolled.
inline SurfacePoint RoundSurface(const Eigen::Vector3f& q, float r, float hl, bool flat_caps) {
    if (flat_caps && q.x() * q.x() + q.y() * q.y() < 0.999f * r * r) {
        const bool top = q.z() > 0.f;
        return {Eigen::Vector3f(0.f, 0.f, top ? 1.f : -1.f), q.x(), q.y(), top ? 2u : 1u};
    }
    const float axis = flat_caps ? q.z() : std::clamp(q.z(), -hl, hl);
    return {q - Eigen::Vector3f(0.f, 0.f, axis), std::atan2(q.y(), q.x()) * r, q.z(), 0u};
}

/// Where a primitive can appear in an image: inclusive pixel rectangle (may extend one pixel
/// past the border) and the smallest depth along the camera z axis [m].
struct ScreenBounds {
    int u0, u1, v0, v1;
    float z_min;
};

/// Conservative ScreenBounds of the box |x_k| <= half_k with pose T_camera_box, clipped to the
/// plane z = z_near (its corners in front plus its edges' crossings of that plane); nullopt when
/// no part of it lies in front of the camera inside the image.
inline std::optional<ScreenBounds> BoxScreenBounds(const Eigen::Isometry3d& T_camera_box,
                                                   const Eigen::Vector3d& half,
                                                   const PinholeCamera& cam, double z_near) {
    Eigen::Vector3d c[8];
    for (int i = 0; i < 8; ++i)
        c[i] = T_camera_box * Eigen::Vector3d(i & 1 ? half.x() : -half.x(),
                                              i & 2 ? half.y() : -half.y(),
                                              i & 4 ? half.z() : -half.z());
    Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
    double z_min = 1e9;
    const auto add = [&](const Eigen::Vector3d& q) {
        lo = lo.cwiseMin(q.head<2>() / q.z()), hi = hi.cwiseMax(q.head<2>() / q.z());
        z_min = std::min(z_min, q.z());
    };
    for (int i = 0; i < 8; ++i) {
        if (c[i].z() >= z_near) add(c[i]);
        for (const int bit : {1, 2, 4}) {
            const Eigen::Vector3d& a = c[i];
            const Eigen::Vector3d& b = c[i | bit];
            if ((i & bit) || (a.z() - z_near) * (b.z() - z_near) >= 0.0) continue;
            add(a + (b - a) * ((z_near - a.z()) / (b.z() - a.z())));
        }
    }
    if (z_min > 1e8) return std::nullopt;
    const auto clip = [](double v, int n) {
        return static_cast<int>(std::clamp(v, -1.0, n * 1.0));
    };
    const ScreenBounds b{clip(std::floor(cam.fx * lo.x() + cam.cx), cam.width),
                         clip(std::ceil(cam.fx * hi.x() + cam.cx), cam.width),
                         clip(std::floor(cam.fy * lo.y() + cam.cy), cam.height),
                         clip(std::ceil(cam.fy * hi.y() + cam.cy), cam.height),
                         static_cast<float>(z_min)};
    if (b.u1 < 0 || b.u0 >= cam.width || b.v1 < 0 || b.v0 >= cam.height) return std::nullopt;
    return b;
}

}  // namespace dynobs::sim
