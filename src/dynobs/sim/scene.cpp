#include "dynobs/sim/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dynobs/sim/body.hpp"

namespace dynobs::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

/// Prefixes a non-empty sub-message with the field it came from.
std::string Nested(const std::string& field, const std::string& message) {
    return message.empty() ? message : field + "." + message;
}

/// A bound for a message, e.g. "5000", "0.001", "1e+300" (6 significant digits).
std::string FormatNumber(double value) {
    char text[32];
    std::snprintf(text, sizeof(text), "%g", value);
    return text;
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
    if (!(t.specular >= 0.0 && t.specular <= 4.0)) return "specular must be in [0, 4]";
    if (!(t.specular_exponent >= 1.0 && t.specular_exponent <= 10000.0))
        return "specular_exponent must be in [1, 10000]";
    if (!(t.emission >= 0.0 && t.emission <= 4.0)) return "emission must be in [0, 4]";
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
    if (!path.segment_speeds_mps.empty() &&
        path.segment_speeds_mps.size() + 1 != path.waypoints.size())
        return "segment_speeds_mps must be empty or hold one speed per segment";
    for (const double v : path.segment_speeds_mps)
        if (!(std::isfinite(v) && v > 0.0)) return "segment_speeds_mps must be positive";
    if (!path.waits_s.empty() && path.waits_s.size() != path.waypoints.size())
        return "waits_s must be empty or hold one wait per waypoint";
    for (const double w : path.waits_s)
        if (!(std::isfinite(w) && w >= 0.0)) return "waits_s must be >= 0 seconds";
    return {};
}

namespace {

/// The agent's own motion: a path, or a push by a person.
std::string ValidateMotion(const Agent& a) {
    if (a.heading_deg && !std::isfinite(*a.heading_deg)) return "heading_deg must be finite";
    const PushSpec& p = a.pushed_by;
    if (p.agent == -1) return Nested("path", Validate(a.path));
    if (p.agent < 0) return "pushed_by.agent must be an agent index >= 0 (or -1: not pushed)";
    if (a.kind != AgentKind::kObject) return "pushed_by: only an object can be pushed";
    if (!a.path.waypoints.empty())
        return "path must be empty for a pushed object: it moves with its person";
    if (a.heading_deg) return "heading_deg must be unset for a pushed object: it takes hers";
    if (!p.offset_m.allFinite()) return "pushed_by.offset_m must be finite";
    if (!(p.release_s >= 0.0)) return "pushed_by.release_s must be >= 0 seconds (or inf)";
    if (!(std::isfinite(p.coast_tau_s) && p.coast_tau_s >= 0.0))
        return "pushed_by.coast_tau_s must be >= 0 seconds";
    return {};
}

}  // namespace

std::string Validate(const Agent& a) {
    if (auto m = ValidateMotion(a); !m.empty()) return m;
    if (!(a.height_m > 0.0 && a.height_m <= 3.0)) return "height_m must be in (0, 3] metres";
    if (!(std::isfinite(a.stride_m) && a.stride_m > 0.0)) return "stride_m must be positive";
    if (!(a.footprint_m.allFinite() && a.footprint_m.minCoeff() > 0.0))
        return "footprint_m must be positive metres";
    if (auto m = Validate(a.texture); !m.empty()) return Nested("texture", m);
    if (auto m = Validate(a.legs_texture); !m.empty()) return Nested("legs_texture", m);
    return Nested("skin_texture", Validate(a.skin_texture));
}

std::string ValidatePusher(const std::vector<Agent>& agents, size_t i) {
    const int by = agents[i].pushed_by.agent;
    if (by < 0) return {};
    const std::string at = "pushed_by.agent " + std::to_string(by);
    if (static_cast<size_t>(by) >= agents.size())
        return at + " is not an agent index (0 to " + std::to_string(agents.size() - 1) + ")";
    if (static_cast<size_t>(by) == i) return at + " is the object itself";
    if (agents[by].kind != AgentKind::kPerson) return at + " is not a person";
    return {};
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
    if (!std::isfinite(c.yaw_rate_dps)) return "yaw_rate_dps must be finite";
    return {};
}

std::string Validate(const StereoRig& r) {
    const std::string side = "[16, " + std::to_string(kMaxImageSide) + "] pixels";
    if (r.width < 16 || r.width > kMaxImageSide) return "width must be in " + side;
    if (r.height < 16 || r.height > kMaxImageSide) return "height must be in " + side;
    if (!(r.hfov_deg > 1.0 && r.hfov_deg < 170.0)) return "hfov_deg must be in (1, 170)";
    if (!(std::isfinite(r.baseline_m) && r.baseline_m > 0.0)) return "baseline_m must be positive";
    if (!(r.frame_rate_hz > 0.0 && r.frame_rate_hz <= kMaxFrameRateHz))
        return "frame_rate_hz must be in (0, " + FormatNumber(kMaxFrameRateHz) + "] Hz";
    return {};
}

std::string Validate(const Scene& s) {
    if (auto m = Validate(s.rig); !m.empty()) return Nested("rig", m);
    if (auto m = Validate(s.camera); !m.empty()) return Nested("camera", m);
    // Checked as doubles: duration_s * frame_rate_hz may be far beyond what lround can hold.
    const double max_duration_s = kMaxFrames / s.rig.frame_rate_hz;
    if (!(s.duration_s > 0.0 && s.duration_s <= max_duration_s))
        return "duration_s must be in (0, " + FormatNumber(max_duration_s) + "] s at rig." +
               "frame_rate_hz " + FormatNumber(s.rig.frame_rate_hz) + " (at most " +
               std::to_string(kMaxFrames) + " frames)";
    if (auto m = Validate(s.floor_texture); !m.empty()) return Nested("floor_texture", m);
    for (size_t i = 0; i < s.boxes.size(); ++i)
        if (auto m = Validate(s.boxes[i]); !m.empty())
            return Nested("boxes[" + std::to_string(i) + "]", m);
    if (s.agents.size() > 65534) return "agents: at most 65534 (16-bit instance ids)";
    for (size_t i = 0; i < s.agents.size(); ++i) {
        std::string m = Validate(s.agents[i]);
        if (m.empty()) m = ValidatePusher(s.agents, i);
        if (!m.empty()) return Nested("agents[" + std::to_string(i) + "]", m);
    }
    for (const auto& light : s.lights)
        if (!light.allFinite()) return "lights must be finite points";
    for (size_t i = 0; i < s.exposure.size(); ++i) {
        const ExposureStep& e = s.exposure[i];
        const std::string field = "exposure[" + std::to_string(i) + "].";
        if (!(std::isfinite(e.factor) && e.factor > 0.0)) return field + "factor must be positive";
        if (!std::isfinite(e.time_s) || (i > 0 && !(e.time_s > s.exposure[i - 1].time_s)))
            return field + "time_s must be finite and increase";
    }
    return {};
}

double ExposureAt(const Scene& scene, double time_s) {
    double factor = 1.0;
    for (const ExposureStep& e : scene.exposure)
        if (e.time_s <= time_s) factor = e.factor;
    return factor;
}

const char* ToString(AgentKind kind) { return kind == AgentKind::kPerson ? "person" : "object"; }

Eigen::Isometry3d CameraPose(const CameraTrajectory& c, double time_s) {
    const PathSample s = SamplePath(c.path, time_s);
    const double turned = c.yaw_rate_dps * std::max(0.0, time_s - c.path.start_delay_s);
    const double yaw =
        (c.yaw_follows_path ? s.yaw_rad : c.yaw_deg * kDegToRad) + turned * kDegToRad;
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
    const double frames = duration_s * rig.frame_rate_hz;  // Validate bounds it by kMaxFrames
    return frames < kMaxFrames ? std::max(1, static_cast<int>(std::lround(frames))) : kMaxFrames;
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
        const PathSample s = SampleAgent(scene.agents, i, time_s);
        const Eigen::Isometry3d T_world_body =
            Eigen::Translation3d(s.position.x(), s.position.y(), 0.0) *
            Eigen::AngleAxisd(s.yaw_rad, Eigen::Vector3d::UnitZ());
        AgentState gt;
        gt.id = static_cast<int>(i);
        gt.kind = ToString(a.kind);
        gt.velocity = s.velocity;
        Eigen::Vector3d centre;
        std::vector<Primitive> parts = AgentParts(a, s, &centre);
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
