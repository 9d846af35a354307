#include "dynobs/sim/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

#include "dynobs/sim/procedural.hpp"
#include "dynobs/sim/ray_hits.hpp"
#include "dynobs/sim/shading.hpp"

namespace dynobs::sim {
namespace {

using Vec3 = Eigen::Vector3f;
using Mat3 = Eigen::Matrix3f;
constexpr float kNear = 0.02f;  // nearest rendered depth [m]

// Scalar forms of the per-pixel products (g++ -O2 does not inline Eigen's generic ones).
Vec3 Mul(const Mat3& m, const Vec3& v) {
    return {m(0, 0) * v.x() + m(0, 1) * v.y() + m(0, 2) * v.z(),
            m(1, 0) * v.x() + m(1, 1) * v.y() + m(1, 2) * v.z(),
            m(2, 0) * v.x() + m(2, 1) * v.y() + m(2, 2) * v.z()};
}
Vec3 Axpy(const Vec3& b, float x, const Vec3& c) {
    return {b.x() + x * c.x(), b.y() + x * c.y(), b.z() + x * c.z()};
}

/// A primitive prepared for one camera: the camera ray d_c = ((u - cx) / fx, (v - cy) / fy, 1)
/// maps to the local ray o + t M d_c, so t is the depth along the camera z axis.
struct Prepared {
    Shape shape;
    Mat3 M, R_world_shape;
    Vec3 o, size;         // ellipsoid: M, o scaled to the unit sphere
    Vec3 lo, hi;          // box: -size - o and size - o
    bool aligned;         // box axes are the world axes: the local ray is the world ray
    ScreenBounds bounds;  // of the bounding box: where and from which depth it can be hit
    int instance;
    TextureParams tex;
};

/// Nearest hit beyond kNear of the local ray p.o + t d, or kNoHit.
float Intersect(const Prepared& p, const Vec3& d) {
    if (p.shape == Shape::kBox) return HitBox(p.lo, p.hi, SafeInverse(d), kNear);
    if (p.shape == Shape::kEllipsoid) return HitSphere(p.o, d, 1.f, kNear);
    if (p.shape == Shape::kCapsule) return HitCapsule(p.o, d, p.size.x(), p.size.z(), kNear);
    return HitCylinder(p.o, d, p.size.x(), p.size.z(), kNear);
}

/// Local surface point of primitive p at local hit point q (ellipsoid: unit-sphere frame).
SurfacePoint SurfaceAt(const Prepared& p, const Vec3& q) {
    if (p.shape == Shape::kBox) return BoxSurface(q, p.size);
    if (p.shape == Shape::kEllipsoid) return EllipsoidSurface(q, p.size);
    return RoundSurface(q, p.size.x(), p.size.z(), p.shape == Shape::kCylinder);
}

/// Half extents of the shape-frame box that bounds a primitive.
Eigen::Vector3d BoundingHalfExtents(const Primitive& p) {
    if (p.shape == Shape::kCapsule) return {p.size.x(), p.size.y(), p.size.z() + p.size.x()};
    return p.size;
}

/// Everything one camera needs per pixel.
struct View {
    Mat3 R_world_camera;
    Vec3 origin;  // camera centre, world [m]
    std::vector<Prepared> prims;
    std::uint32_t noise_seed;
};

View PrepareView(const SceneState& state, const Eigen::Isometry3d& T_world_camera,
                 const PinholeCamera& cam, std::uint32_t sim_seed, std::uint32_t noise_seed) {
    View view;
    view.R_world_camera = T_world_camera.linear().cast<float>();
    view.origin = T_world_camera.translation().cast<float>();
    view.noise_seed = noise_seed;
    for (const Primitive& prim : state.primitives) {
        Prepared p{};
        const Eigen::Isometry3d T_shape_camera = prim.T_world_shape.inverse() * T_world_camera;
        const auto bounds =
            BoxScreenBounds(T_shape_camera.inverse(), BoundingHalfExtents(prim), cam, kNear);
        if (!bounds) continue;
        p.bounds = *bounds;
        Eigen::Matrix3d M = T_shape_camera.linear();
        Eigen::Vector3d o = T_shape_camera.translation();
        if (prim.shape == Shape::kEllipsoid) {
            M = prim.size.cwiseInverse().asDiagonal() * M;
            o = o.cwiseQuotient(prim.size);
        }
        p.shape = prim.shape;
        p.M = M.cast<float>();
        p.R_world_shape = prim.T_world_shape.linear().cast<float>();
        p.o = o.cast<float>();
        p.size = prim.size.cast<float>();
        p.lo = -p.size - p.o;
        p.hi = p.size - p.o;
        p.aligned = prim.shape == Shape::kBox && prim.T_world_shape.linear().isIdentity(0.0);
        p.instance = prim.instance;
        p.tex = PrepareTexture(prim.texture, sim_seed);
        view.prims.push_back(p);
    }
    return view;
}

/// Per-thread agent pixel counts for visible_fraction (index = instance id).
struct Counts {
    std::vector<int> visible, covered, last_pixel;
};

/// Frame-wide constants shared by all rows.
struct Context {
    Context(const PinholeCamera& cam, const RenderConfig& c, const Scene& scene, double time_s,
            std::uint32_t sim_seed)
        : config(c), floor(PrepareTexture(scene.floor_texture, sim_seed)) {
        for (int u = 0; u < cam.width; ++u) ray_x.push_back(float((u - cam.cx) / cam.fx));
        for (int v = 0; v < cam.height; ++v) ray_y.push_back(float((v - cam.cy) / cam.fy));
        inv_fx = float(1.0 / cam.fx);
        lighting = {float(c.gain * ExposureAt(scene, time_s)),
                    float(c.ambient),
                    c.light_dir_world.normalized().cast<float>(),
                    {}};
        for (const auto& p : scene.lights) lighting.points.push_back(p.cast<float>());
    }
    RenderConfig config;
    Lighting lighting;
    TextureParams floor;
    std::vector<float> ray_x, ray_y;  // precomputed ray directions (u - cx) / fx, (v - cy) / fy
    float inv_fx;
};

/// Grey level of a hit at depth t along camera ray d (prim < 0: the floor).
float Radiance(const Context& ctx, const View& view, int prim, float t, const Vec3& d) {
    const Vec3 dir = Mul(view.R_world_camera, d);
    const Vec3 x = Axpy(view.origin, t, dir);
    if (prim < 0)
        return Shade(ctx.lighting, ctx.floor, {Vec3::UnitZ(), x.x(), x.y(), 0u}, x, dir, t,
                     ctx.inv_fx);
    const Prepared& p = view.prims[static_cast<size_t>(prim)];
    SurfacePoint f = SurfaceAt(p, Axpy(p.o, t, Mul(p.M, d)));
    f.normal = Mul(p.R_world_shape, f.normal);
    return Shade(ctx.lighting, p.tex, f, x, dir, t, ctx.inv_fx);
}

/// A primitive whose rectangle covers the current row, with the row's part of its local ray.
struct Active {
    const Prepared* p;
    Vec3 base;  // M (0, y, 1): the local ray is base + x M.col(0)
    int index;
};

/// Nearest hit along the ray of pixel (u, row) among the row's primitives, sorted by z_min
/// (-2 sky, -1 floor). With `counts`, also counts the agents the ray would hit if unoccluded.
int Trace(const View& view, const std::vector<Active>& active, int u, float x, const Vec3& d,
          int pixel, Counts* counts, float* depth) {
    float best = kNoHit;
    int hit = -2;
    const float dz = view.R_world_camera.row(2).dot(d);
    if (dz < 0.f && -view.origin.z() / dz > kNear) best = -view.origin.z() / dz, hit = -1;
    const Vec3 inv_world = SafeInverse(Mul(view.R_world_camera, d));  // for all aligned boxes
    for (const Active& a : active) {
        const Prepared& p = *a.p;
        if (p.bounds.z_min > best) {  // nothing of it can be nearer; agents still count coverage
            if (!counts) break;
            if (p.instance == 0) continue;
        }
        if (u < p.bounds.u0 || u > p.bounds.u1) continue;
        const float t = p.aligned ? HitBox(p.lo, p.hi, inv_world, kNear)
                                  : Intersect(p, Axpy(a.base, x, p.M.col(0)));
        if (t == kNoHit) continue;
        if (counts && p.instance > 0) {
            const auto id = static_cast<size_t>(p.instance);
            if (counts->last_pixel[id] != pixel)
                counts->last_pixel[id] = pixel, ++counts->covered[id];
        }
        if (t < best) best = t, hit = a.index;
    }
    *depth = best;
    return hit;
}

/// Renders row v of one view; depth, instance and counts only for the left view (non-null).
void RenderRow(const Context& ctx, const View& view, int v, cv::Mat* grey, cv::Mat* depth,
               cv::Mat* instance, Counts* counts) {
    const float y = ctx.ray_y[static_cast<size_t>(v)];
    std::vector<Active> active;
    for (size_t i = 0; i < view.prims.size(); ++i) {
        const Prepared& p = view.prims[i];
        if (p.bounds.v0 <= v && v <= p.bounds.v1)
            active.push_back({&p, p.M.col(1) * y + p.M.col(2), static_cast<int>(i)});
    }
    std::sort(active.begin(), active.end(), [](const Active& a, const Active& b) {
        return a.p->bounds.z_min < b.p->bounds.z_min;
    });
    for (int u = 0; u < grey->cols; ++u) {
        const float x = ctx.ray_x[static_cast<size_t>(u)];
        const Vec3 d(x, y, 1.f);
        const int pixel = v * grey->cols + u;
        float t = 0.f;
        const int hit = Trace(view, active, u, x, d, pixel, counts, &t);
        const float radiance =
            hit == -2 ? float(ctx.config.sky_grey) : Radiance(ctx, view, hit, t, d);
        const std::uint32_t key = view.noise_seed + static_cast<std::uint32_t>(pixel) * 0x9e3779b9u;
        const float noise = float(ctx.config.noise_sigma) * Gaussian(key);
        grey->at<std::uint8_t>(v, u) = cv::saturate_cast<std::uint8_t>(radiance + noise);
        if (!depth) continue;
        const int id = hit >= 0 ? view.prims[static_cast<size_t>(hit)].instance : 0;
        depth->at<float>(v, u) = hit == -2 ? 0.f : t;
        instance->at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(id);
        ++counts->visible[static_cast<size_t>(id)];
    }
}

/// Renders both views with num_threads workers on interleaved rows (balances the load); returns
/// the per-thread agent counts of the left view.
std::vector<Counts> RenderPair(const Context& ctx, const View& left, const View& right,
                               int num_threads, size_t num_ids, RenderedFrame* out) {
    const Counts zero{std::vector<int>(num_ids, 0), std::vector<int>(num_ids, 0),
                      std::vector<int>(num_ids, -1)};
    std::vector<Counts> counts(static_cast<size_t>(num_threads), zero);
    const auto work = [&](int k) {
        for (int v = k; v < out->left.rows; v += num_threads) {
            RenderRow(ctx, left, v, &out->left, &out->depth, &out->instance,
                      &counts[static_cast<size_t>(k)]);
            RenderRow(ctx, right, v, &out->right, nullptr, nullptr, nullptr);
        }
    };
    std::vector<std::thread> threads;
    for (int k = 1; k < num_threads; ++k) threads.emplace_back(work, k);
    work(0);
    for (auto& t : threads) t.join();
    return counts;
}

/// visible_fraction = visible / unoccluded pixels; in_fov = the position projects into the image.
void FinishAgents(const std::vector<Counts>& counts, const PinholeCamera& cam,
                  const Eigen::Isometry3d& T_world_camera, std::vector<AgentState>* agents) {
    for (AgentState& a : *agents) {
        const auto id = static_cast<size_t>(a.id + 1);
        int visible = 0, covered = 0;
        for (const Counts& c : counts) visible += c.visible[id], covered += c.covered[id];
        a.visible_fraction = covered > 0 ? std::min(1.0, double(visible) / covered) : 0.0;
        const auto uv = cam.Project((T_world_camera.inverse() * a.position).cast<float>());
        a.in_fov = uv.has_value() && cam.Contains(*uv);
    }
}

}  // namespace

std::string Validate(const RenderConfig& c) {
    if (c.num_threads < 1 || c.num_threads > 256) return "num_threads must be in [1, 256]";
    if (!(c.noise_sigma >= 0.0 && c.noise_sigma <= 50.0)) return "noise_sigma must be in [0, 50]";
    if (!(c.ambient >= 0.0 && c.ambient <= 1.0)) return "ambient must be in [0, 1]";
    if (!(c.gain > 0.0 && c.gain <= 255.0)) return "gain must be in (0, 255]";
    if (!(c.sky_grey >= 0.0 && c.sky_grey <= 255.0)) return "sky_grey must be in [0, 255]";
    if (!(c.light_dir_world.allFinite() && c.light_dir_world.norm() > 1e-9))
        return "light_dir_world must be a finite non-zero vector";
    if (c.motion_blur_samples < 1 || c.motion_blur_samples > 15 || c.motion_blur_samples % 2 == 0)
        return "motion_blur_samples must be odd, in [1, 15]";
    if (!(c.shutter_s >= 0.0 && c.shutter_s <= 1.0)) return "shutter_s must be in [0, 1] seconds";
    return {};
}

RenderedFrame Simulator::RenderAt(double time_s, int frame_index) const {
    const PinholeCamera cam = camera();
    RenderedFrame out;
    out.time_s = time_s;
    SceneState state = EvaluateScene(scene_, out.time_s);
    out.T_world_camera = state.T_world_camera;
    const std::uint32_t sim_seed =
        Mix(static_cast<std::uint32_t>(seed_)) ^ static_cast<std::uint32_t>(seed_ >> 32);
    const std::uint32_t frame_key = Mix(sim_seed ^ Mix(static_cast<std::uint32_t>(frame_index)));
    const View left = PrepareView(state, out.T_world_camera, cam, sim_seed, Mix(frame_key ^ 1u));
    const View right =
        PrepareView(state, out.T_world_camera * Eigen::Translation3d(cam.baseline_m, 0.0, 0.0), cam,
                    sim_seed, Mix(frame_key ^ 2u));
    const Context ctx(cam, config_, scene_, time_s, sim_seed);
    out.left.create(cam.height, cam.width, CV_8UC1);
    out.right.create(cam.height, cam.width, CV_8UC1);
    out.depth.create(cam.height, cam.width, CV_32FC1);
    out.instance.create(cam.height, cam.width, CV_16UC1);
    const auto counts =
        RenderPair(ctx, left, right, config_.num_threads, scene_.agents.size() + 1, &out);
    FinishAgents(counts, cam, out.T_world_camera, &state.agents);
    out.agents = std::move(state.agents);
    return out;
}

}  // namespace dynobs::sim
