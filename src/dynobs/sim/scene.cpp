#include "dynobs/sim/scene.hpp"

#include <algorithm>
#include <cmath>

namespace dynobs::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kNominalHeightM = 1.75;  // the body proportions below are for this stature

/// Prefixes a non-empty sub-message with the field it came from.
std::string Nested(const std::string& field, const std::string& message) {
    return message.empty() ? message : field + "." + message;
}

/// Unit vector hanging straight down, swung forward (towards local +x) by angle_rad.
Eigen::Vector3d Swing(double angle_rad) { return {std::sin(angle_rad), 0.0, -std::cos(angle_rad)}; }

/// Same pattern family, one distinct pattern per body part.
Texture Part(Texture texture, std::uint32_t part) {
    texture.seed = texture.seed * 0x9E3779B1u + part;
    return texture;
}

/// A primitive at `centre` with the world axes (instance 0 until PlaceParts).
Primitive Centred(Shape shape, const Eigen::Vector3d& centre, const Eigen::Vector3d& size,
                  const Texture& texture) {
    Primitive p;
    p.shape = shape;
    p.T_world_shape.translation() = centre;
    p.size = size;
    p.texture = texture;
    return p;
}

/// A capsule from a to b. Its x axis is fixed by body y, so the texture seam stays at the back.
Primitive Capsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                  const Texture& texture) {
    Primitive p =
        Centred(Shape::kCapsule, 0.5 * (a + b), {radius, radius, 0.5 * (b - a).norm()}, texture);
    const Eigen::Vector3d z = (b - a).normalized();
    const Eigen::Vector3d helper =
        std::abs(z.y()) < 0.9 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d x = helper.cross(z).normalized();
    p.T_world_shape.linear() << x, z.cross(x), z;
    return p;
}

/// Joint angles of one side of the body at gait phase `phase` (amp = 0 stands still).
struct SideAngles {
    double thigh, shin, upper_arm, forearm;
};
SideAngles GaitAngles(double phase, double amp) {
    SideAngles a{};
    a.thigh = amp * 0.45 * std::sin(phase);  // hip swing +-26 deg
    // The knee flexes during the forward swing (cos > 0) and is straight in stance.
    a.shin = a.thigh - amp * 1.0 * std::pow(std::max(0.0, std::cos(phase)), 2.0);
    a.upper_arm = -amp * 0.35 * std::sin(phase);  // arms swing against the same-side leg
    a.forearm = a.upper_arm + 0.3 + 0.5 * std::max(0.0, a.upper_arm);
    return a;
}

/// The 11 parts of a walking person in its body frame (x forward, y left, z up, feet at z = 0).
/// Returns the parts; `torso` receives the torso centre.
std::vector<Primitive> PersonParts(const Agent& agent, double phase, double amp,
                                   Eigen::Vector3d* torso) {
    const double k = agent.height_m / kNominalHeightM;
    const double thigh = 0.42 * k, shin = 0.42 * k, foot_r = 0.05 * k;
    const SideAngles side[2] = {GaitAngles(phase, amp), GaitAngles(phase + kPi, amp)};
    // The lowest foot touches the floor: this gives the body its natural bob.
    double hip_z = 0.0;
    for (const SideAngles& s : side)
        hip_z = std::max(hip_z, thigh * std::cos(s.thigh) + shin * std::cos(s.shin) + foot_r);
    const Texture &shirt = agent.texture, &skin = agent.skin_texture, &legs = agent.legs_texture;
    *torso = {0.0, 0.0, hip_z + 0.30 * k};
    std::vector<Primitive> parts;
    parts.push_back(
        Centred(Shape::kEllipsoid, *torso, k * Eigen::Vector3d(0.12, 0.20, 0.34), Part(shirt, 0)));
    parts.push_back(Centred(Shape::kEllipsoid, {0.0, 0.0, hip_z + 0.74 * k},
                            k * Eigen::Vector3d(0.10, 0.085, 0.12), Part(skin, 1)));
    parts.push_back(Centred(Shape::kCylinder, {0.0, 0.0, hip_z + 0.64 * k},
                            k * Eigen::Vector3d(0.05, 0.05, 0.06), Part(skin, 2)));
    for (int i = 0; i < 2; ++i) {
        const double y = i == 0 ? 1.0 : -1.0;
        const SideAngles& s = side[i];
        const std::uint32_t n = static_cast<std::uint32_t>(i);
        const Eigen::Vector3d shoulder(0.0, 0.20 * k * y, hip_z + 0.52 * k);
        const Eigen::Vector3d elbow = shoulder + 0.30 * k * Swing(s.upper_arm);
        parts.push_back(Capsule(shoulder, elbow, 0.045 * k, Part(shirt, 3 + n)));
        parts.push_back(
            Capsule(elbow, elbow + 0.28 * k * Swing(s.forearm), 0.04 * k, Part(skin, 5 + n)));
        const Eigen::Vector3d hip(0.0, 0.10 * k * y, hip_z);
        const Eigen::Vector3d knee = hip + thigh * Swing(s.thigh);
        parts.push_back(Capsule(hip, knee, 0.07 * k, Part(legs, 7 + n)));
        parts.push_back(Capsule(knee, knee + shin * Swing(s.shin), foot_r, Part(legs, 9 + n)));
    }
    return parts;
}

StaticBox Box(const Eigen::Vector3d& min, const Eigen::Vector3d& max, double albedo,
              std::uint32_t seed) {
    return StaticBox{min, max, Texture{albedo, 0.5, 0.02, 3, seed}};
}

}  // namespace

std::string Validate(const Texture& t) {
    if (!(t.albedo >= 0.0 && t.albedo <= 1.0)) return "albedo must be in [0, 1]";
    if (!(t.contrast >= 0.0 && t.contrast <= 1.0)) return "contrast must be in [0, 1]";
    if (!(std::isfinite(t.cell_m) && t.cell_m > 0.0)) return "cell_m must be positive metres";
    if (t.octaves < 1 || t.octaves > 8) return "octaves must be in [1, 8]";
    return {};
}

std::string Validate(const Path& path) {
    if (path.waypoints.empty()) return "waypoints must not be empty";
    for (const auto& w : path.waypoints)
        if (!w.allFinite()) return "waypoints must be finite";
    if (!(std::isfinite(path.speed_mps) && path.speed_mps > 0.0))
        return "speed_mps must be positive (one waypoint stands still)";
    if (!(std::isfinite(path.start_delay_s) && path.start_delay_s >= 0.0))
        return "start_delay_s must be >= 0 seconds";
    return {};
}

std::string Validate(const Agent& a) {
    if (auto m = Validate(a.path); !m.empty()) return Nested("path", m);
    if (!(a.height_m > 0.0 && a.height_m <= 3.0)) return "height_m must be in (0, 3] metres";
    if (!(std::isfinite(a.stride_m) && a.stride_m > 0.0)) return "stride_m must be positive";
    if (!(a.footprint_m.allFinite() && a.footprint_m.minCoeff() > 0.0))
        return "footprint_m must be positive metres";
    if (auto m = Validate(a.texture); !m.empty()) return Nested("texture", m);
    if (auto m = Validate(a.legs_texture); !m.empty()) return Nested("legs_texture", m);
    return Nested("skin_texture", Validate(a.skin_texture));
}

std::string Validate(const StaticBox& b) {
    if (!b.min.allFinite() || !b.max.allFinite()) return "min and max must be finite";
    if (!((b.max - b.min).minCoeff() > 0.0)) return "max must exceed min on every axis";
    return Nested("texture", Validate(b.texture));
}

std::string Validate(const CameraTrajectory& c) {
    if (auto m = Validate(c.path); !m.empty()) return Nested("path", m);
    if (!(std::isfinite(c.height_m) && c.height_m > 0.0)) return "height_m must be positive";
    if (!(c.tilt_deg > -90.0 && c.tilt_deg < 90.0)) return "tilt_deg must be in (-90, 90)";
    if (!std::isfinite(c.yaw_deg)) return "yaw_deg must be finite";
    return {};
}

std::string Validate(const StereoRig& r) {
    if (r.width < 16 || r.height < 16) return "width and height must be at least 16 pixels";
    if (!(r.hfov_deg > 1.0 && r.hfov_deg < 170.0)) return "hfov_deg must be in (1, 170)";
    if (!(std::isfinite(r.baseline_m) && r.baseline_m > 0.0)) return "baseline_m must be positive";
    if (!(std::isfinite(r.frame_rate_hz) && r.frame_rate_hz > 0.0))
        return "frame_rate_hz must be positive";
    return {};
}

std::string Validate(const Scene& s) {
    if (auto m = Validate(s.rig); !m.empty()) return Nested("rig", m);
    if (auto m = Validate(s.camera); !m.empty()) return Nested("camera", m);
    if (!(std::isfinite(s.duration_s) && s.duration_s > 0.0)) return "duration_s must be positive";
    if (auto m = Validate(s.floor_texture); !m.empty()) return Nested("floor_texture", m);
    for (size_t i = 0; i < s.boxes.size(); ++i)
        if (auto m = Validate(s.boxes[i]); !m.empty())
            return Nested("boxes[" + std::to_string(i) + "]", m);
    if (s.agents.size() > 65534) return "agents: at most 65534 (16-bit instance ids)";
    for (size_t i = 0; i < s.agents.size(); ++i)
        if (auto m = Validate(s.agents[i]); !m.empty())
            return Nested("agents[" + std::to_string(i) + "]", m);
    return {};
}

PathSample SamplePath(const Path& path, double time_s) {
    const auto& w = path.waypoints;
    PathSample s;
    s.position = w.front();
    const bool started = time_s >= path.start_delay_s;
    double remaining = path.speed_mps * std::max(0.0, time_s - path.start_delay_s);
    for (size_t i = 0; i + 1 < w.size(); ++i) {
        const Eigen::Vector2d segment = w[i + 1] - w[i];
        const double length = segment.norm();
        if (length <= 0.0) continue;
        const Eigen::Vector2d dir = segment / length;
        s.yaw_rad = std::atan2(dir.y(), dir.x());
        if (remaining < length) {
            s.position = w[i] + remaining * dir;
            s.distance_m += remaining;
            if (started) s.velocity = path.speed_mps * dir;
            return s;
        }
        remaining -= length;
        s.distance_m += length;
    }
    s.position = w.back();
    return s;
}

const char* ToString(AgentKind kind) { return kind == AgentKind::kPerson ? "person" : "object"; }

Eigen::Isometry3d CameraPose(const CameraTrajectory& c, double time_s) {
    const PathSample s = SamplePath(c.path, time_s);
    const double yaw = c.yaw_follows_path ? s.yaw_rad : c.yaw_deg * kDegToRad;
    const double tilt = c.tilt_deg * kDegToRad;
    const Eigen::Vector3d forward(std::cos(tilt) * std::cos(yaw), std::cos(tilt) * std::sin(yaw),
                                  -std::sin(tilt));
    const Eigen::Vector3d right(std::sin(yaw), -std::cos(yaw), 0.0);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() << right, forward.cross(right), forward;  // camera y = z x x points down
    T.translation() = Eigen::Vector3d(s.position.x(), s.position.y(), c.height_m);
    return T;
}

PinholeCamera StereoRig::LeftCamera() const {
    const double f = 0.5 * width / std::tan(0.5 * hfov_deg * kDegToRad);
    return PinholeCamera{f, f, 0.5 * (width - 1), 0.5 * (height - 1), width, height, baseline_m};
}

int Scene::num_frames() const {
    return std::max(1, static_cast<int>(std::lround(duration_s * rig.frame_rate_hz)));
}

SceneState EvaluateScene(const Scene& scene, double time_s) {
    SceneState state;
    state.time_s = time_s;
    state.T_world_camera = CameraPose(scene.camera, time_s);
    for (const StaticBox& b : scene.boxes)
        state.primitives.push_back(
            Centred(Shape::kBox, 0.5 * (b.min + b.max), 0.5 * (b.max - b.min), b.texture));
    for (size_t i = 0; i < scene.agents.size(); ++i) {
        const Agent& a = scene.agents[i];
        const PathSample s = SamplePath(a.path, time_s);
        const Eigen::Isometry3d T_world_body =
            Eigen::Translation3d(s.position.x(), s.position.y(), 0.0) *
            Eigen::AngleAxisd(s.yaw_rad, Eigen::Vector3d::UnitZ());
        AgentState gt;
        gt.id = static_cast<int>(i);
        gt.kind = ToString(a.kind);
        gt.velocity = s.velocity;
        Eigen::Vector3d centre(0.0, 0.0, 0.5 * a.height_m);
        std::vector<Primitive> parts;
        if (a.kind == AgentKind::kPerson) {
            const double amp = s.velocity.squaredNorm() > 0.0 ? 1.0 : 0.0;
            parts = PersonParts(a, 2.0 * kPi * s.distance_m / a.stride_m, amp, &centre);
        } else {
            const Eigen::Vector3d half(0.5 * a.footprint_m.x(), 0.5 * a.footprint_m.y(),
                                       0.5 * a.height_m);
            parts.push_back(Centred(Shape::kBox, centre, half, a.texture));
        }
        gt.position = T_world_body * centre;
        for (Primitive& p : parts) {  // body frame -> world, tagged with the instance id
            p.T_world_shape = T_world_body * p.T_world_shape;
            p.instance = static_cast<int>(i) + 1;
            state.primitives.push_back(std::move(p));
        }
        state.agents.push_back(gt);
    }
    return state;
}

Scene DemoScene() {
    Scene s;
    s.camera.path = Path{{{0.0, 0.0}, {3.0, 0.0}}, 0.3, 0.0};
    // Room x in [-2, 8], y in [-4, 4]: 0.2 m walls, 2.8 m high, a ceiling slab on top.
    s.boxes.push_back(Box({8.0, -4.2, 0.0}, {8.2, 4.2, 3.0}, 0.55, 11));
    s.boxes.push_back(Box({-2.2, -4.2, 0.0}, {-2.0, 4.2, 3.0}, 0.55, 12));
    s.boxes.push_back(Box({-2.0, 4.0, 0.0}, {8.0, 4.2, 3.0}, 0.6, 13));
    s.boxes.push_back(Box({-2.0, -4.2, 0.0}, {8.0, -4.0, 3.0}, 0.5, 14));
    s.boxes.push_back(Box({-2.2, -4.2, 2.8}, {8.2, 4.2, 3.0}, 0.65, 15));
    s.boxes.push_back(Box({2.7, -1.2, 0.0}, {3.3, -0.6, 0.8}, 0.45, 16));  // the box, 3 m ahead
    s.boxes.push_back(Box({5.8, -2.7, 0.0}, {6.2, -2.3, 2.8}, 0.5, 17));   // pillars
    s.boxes.push_back(Box({5.8, 2.4, 0.0}, {6.2, 2.8, 2.8}, 0.5, 18));
    Agent person;
    person.path = Path{{{4.2, -3.0}, {4.2, 3.0}, {6.5, 3.3}}, 1.2, 1.0};
    s.agents.push_back(person);
    return s;
}

Scene EndToEndScene() {
    Scene s;  // the default 752x480 rig: the pipeline matches at half of it, as the paper
    s.duration_s = 4.0;
    s.camera.path = Path{{{0.0, 0.0}, {3.0, 0.0}}, 0.25, 0.0};
    // The static box (boxes.front()): the object passes in front of it only before t = 0.5 s.
    s.boxes.push_back(Box({4.2, -2.6, 0.0}, {4.8, -2.0, 0.8}, 0.45, 21));
    s.boxes.push_back(Box({8.0, -9.0, 0.0}, {8.2, 9.0, 3.0}, 0.55, 22));  // far back wall
    Agent object;
    object.kind = AgentKind::kObject;
    object.path = Path{{{3.4, -2.0}, {3.4, 3.0}}, 1.0, 0.0};
    object.height_m = 1.7;
    s.agents.push_back(object);
    return s;
}

}  // namespace dynobs::sim
