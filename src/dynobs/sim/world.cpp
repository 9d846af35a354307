#include "dynobs/sim/world.hpp"

#include <algorithm>
#include <cmath>

namespace dynobs::sim {
namespace {

/// Positive, finite metres.
bool Positive(double v) { return std::isfinite(v) && v > 0.0; }

std::string WithTexture(const Texture& texture) {
    const std::string m = Validate(texture);
    return m.empty() ? m : "texture." + m;
}

/// Samples the rectangle lo + s e1 + t e2 (s in [0, a], t in [0, b]) at about `step`.
void SampleRect(const Eigen::Vector3d& lo, const Eigen::Vector3d& e1, double a,
                const Eigen::Vector3d& e2, double b, double step,
                std::vector<Eigen::Vector3f>* out) {
    const int n1 = std::max(1, int(std::ceil(a / step))),
              n2 = std::max(1, int(std::ceil(b / step)));
    for (int i = 0; i <= n1; ++i)
        for (int j = 0; j <= n2; ++j)
            out->push_back((lo + e1 * (a * i / n1) + e2 * (b * j / n2)).cast<float>());
}

bool OverFootprint(const std::vector<StaticBox>& boxes, double x, double y) {
    for (const StaticBox& b : boxes)
        if (b.min.z() <= 1e-6 && x > b.min.x() && x < b.max.x() && y > b.min.y() && y < b.max.y())
            return true;
    return false;
}

}  // namespace

std::string Validate(const WallSpec& w) {
    const Eigen::Vector2d d = w.to - w.from;
    if (!w.from.allFinite() || !w.to.allFinite()) return "from and to must be finite";
    if (!((d.x() == 0.0) != (d.y() == 0.0))) return "from-to must be parallel to x or y, non-zero";
    if (!Positive(w.height_m) || !Positive(w.thickness_m))
        return "height_m, thickness_m must be > 0";
    for (const Doorway& g : w.doorways) {
        if (!Positive(g.width_m) || !Positive(g.height_m)) return "doorways: sizes must be > 0";
        if (!(g.at_m - 0.5 * g.width_m >= 0.0 && g.at_m + 0.5 * g.width_m <= d.norm()))
            return "doorways: at_m -+ width_m / 2 must lie within the wall";
    }
    return WithTexture(w.texture);
}

std::vector<StaticBox> WallBoxes(const WallSpec& w) {
    const Eigen::Vector2d d = w.to - w.from;
    const double length = d.norm();
    const Eigen::Vector2d dir = d / length;
    const Eigen::Vector2d half_t =
        0.5 * w.thickness_m * Eigen::Vector2d(dir.y(), dir.x()).cwiseAbs();
    // The solid intervals along the wall: [0, length] minus the gaps (a gap is [a, b] to height h).
    std::vector<Doorway> gaps = w.doorways;
    std::sort(gaps.begin(), gaps.end(),
              [](const Doorway& a, const Doorway& b) { return a.at_m < b.at_m; });
    std::vector<StaticBox> boxes;
    const auto add = [&](double a, double b, double z0, double z1) {
        if (b - a < 1e-6 || z1 - z0 < 1e-6) return;
        const Eigen::Vector2d p = w.from + a * dir, q = w.from + b * dir;
        const Eigen::Vector2d lo = p.cwiseMin(q) - half_t, hi = p.cwiseMax(q) + half_t;
        boxes.push_back({{lo.x(), lo.y(), z0}, {hi.x(), hi.y(), z1}, w.texture});
        boxes.back().texture.seed += static_cast<std::uint32_t>(boxes.size());
    };
    double start = 0.0;
    for (const Doorway& g : gaps) {
        add(start, g.at_m - 0.5 * g.width_m, 0.0, w.height_m);
        add(g.at_m - 0.5 * g.width_m, g.at_m + 0.5 * g.width_m, g.height_m, w.height_m);
        start = g.at_m + 0.5 * g.width_m;
    }
    add(start, length, 0.0, w.height_m);
    return boxes;
}

std::string Validate(const RoomSpec& r) {
    if (!r.min.allFinite() || !r.max.allFinite() || !((r.max - r.min).minCoeff() > 0.0))
        return "max must exceed min on x and y";
    if (!Positive(r.height_m) || !Positive(r.thickness_m))
        return "height_m, thickness_m must be > 0";
    return WithTexture(r.texture);
}

std::vector<StaticBox> RoomBoxes(const RoomSpec& r) {
    const double t = r.thickness_m, h = r.height_m + (r.ceiling ? t : 0.0);
    const Eigen::Vector2d lo = r.min.array() - t, hi = r.max.array() + t;
    std::vector<StaticBox> b;
    b.push_back({{lo.x(), lo.y(), 0.0}, {r.min.x(), hi.y(), h}, r.texture});
    b.push_back({{r.max.x(), lo.y(), 0.0}, {hi.x(), hi.y(), h}, r.texture});
    b.push_back({{r.min.x(), lo.y(), 0.0}, {r.max.x(), r.min.y(), h}, r.texture});
    b.push_back({{r.min.x(), r.max.y(), 0.0}, {r.max.x(), hi.y(), h}, r.texture});
    if (r.ceiling) b.push_back({{lo.x(), lo.y(), r.height_m}, {hi.x(), hi.y(), h}, r.texture});
    for (size_t i = 0; i < b.size(); ++i) b[i].texture.seed += static_cast<std::uint32_t>(i);
    return b;
}

std::string Validate(const PillarSpec& p) {
    if (!p.centre.allFinite()) return "centre must be finite";
    if (!(p.size_m.allFinite() && p.size_m.minCoeff() > 0.0) || !Positive(p.height_m))
        return "size_m and height_m must be > 0";
    return WithTexture(p.texture);
}

StaticBox PillarBox(const PillarSpec& p) {
    const Eigen::Vector2d lo = p.centre - 0.5 * p.size_m, hi = p.centre + 0.5 * p.size_m;
    return {{lo.x(), lo.y(), 0.0}, {hi.x(), hi.y(), p.height_m}, p.texture};
}

std::string Validate(const TableSpec& t) {
    if (!t.centre.allFinite()) return "centre must be finite";
    if (!(t.size_m.allFinite() && t.size_m.minCoeff() > 0.0)) return "size_m must be > 0";
    if (!Positive(t.top_thickness_m) || !(t.height_m > t.top_thickness_m))
        return "height_m must exceed top_thickness_m > 0";
    if (!Positive(t.leg_m) || !(2.0 * t.leg_m < t.size_m.minCoeff()))
        return "leg_m must be > 0 and under half the top";
    return WithTexture(t.texture);
}

std::vector<StaticBox> TableBoxes(const TableSpec& t) {
    const Eigen::Vector2d lo = t.centre - 0.5 * t.size_m, hi = t.centre + 0.5 * t.size_m;
    const double leg_top = t.height_m - t.top_thickness_m;
    std::vector<StaticBox> b{{{lo.x(), lo.y(), leg_top}, {hi.x(), hi.y(), t.height_m}, t.texture}};
    for (int i = 0; i < 4; ++i) {
        const double x = i & 1 ? hi.x() - t.leg_m : lo.x(), y = i & 2 ? hi.y() - t.leg_m : lo.y();
        b.push_back({{x, y, 0.0}, {x + t.leg_m, y + t.leg_m, leg_top}, t.texture});
        b.back().texture.seed += static_cast<std::uint32_t>(i + 1);
    }
    return b;
}

Path OffsetPath(const Path& path, double offset_m) {
    Path out = path;
    const auto& w = path.waypoints;
    const auto left_of = [](const Eigen::Vector2d& d) { return Eigen::Vector2d(-d.y(), d.x()); };
    for (size_t i = 0; i < w.size(); ++i) {
        Eigen::Vector2d in = Eigen::Vector2d::Zero(), out_dir = Eigen::Vector2d::Zero();
        if (i > 0 && (w[i] - w[i - 1]).norm() > 0.0) in = (w[i] - w[i - 1]).normalized();
        if (i + 1 < w.size() && (w[i + 1] - w[i]).norm() > 0.0)
            out_dir = (w[i + 1] - w[i]).normalized();
        const Eigen::Vector2d any = in.norm() > 0.0 ? in : out_dir;
        Eigen::Vector2d left = left_of(in + out_dir);
        // Mitre joint: along the bisector, lengthened so each segment stays offset_m away.
        if (left.norm() < 1e-9) left = any.norm() > 0.0 ? left_of(any) : Eigen::Vector2d::UnitY();
        left.normalize();
        const double cos_half = any.norm() > 0.0 ? std::max(0.2, left.dot(left_of(any))) : 1.0;
        out.waypoints[i] = w[i] + offset_m / cos_half * left;
    }
    return out;
}

std::string Validate(const GroupSpec& g) {
    if (g.count < 1 || g.count > 50) return "count must be in [1, 50]";
    if (!(std::isfinite(g.spacing_m) && g.spacing_m >= 0.3)) return "spacing_m must be >= 0.3";
    return {};
}

std::vector<Agent> GroupMembers(const Agent& agent, const GroupSpec& g) {
    std::vector<Agent> members;
    for (int k = 0; k < g.count; ++k) {
        Agent a = agent;
        a.path = OffsetPath(agent.path, (k - 0.5 * (g.count - 1)) * g.spacing_m);
        const auto salt = static_cast<std::uint32_t>(7919 * k);
        a.texture.seed += salt, a.legs_texture.seed += salt, a.skin_texture.seed += salt;
        members.push_back(a);
    }
    return members;
}

std::vector<Eigen::Vector3f> SampleStaticMap(const Scene& scene, double spacing_m) {
    std::vector<Eigen::Vector3f> points;
    Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
    for (const StaticBox& b : scene.boxes) {
        lo = lo.cwiseMin(b.min.head<2>()), hi = hi.cwiseMax(b.max.head<2>());
        const Eigen::Vector3d e = b.max - b.min;
        for (int k = 0; k < 3; ++k) {  // the two faces normal to axis k
            const int i = (k + 1) % 3, j = (k + 2) % 3;
            for (const double side : {0.0, 1.0}) {
                if (k == 2 && side == 0.0 && b.min.z() <= 1e-6) continue;  // on the floor
                Eigen::Vector3d corner = b.min;
                corner[k] += side * e[k];
                SampleRect(corner, Eigen::Vector3d::Unit(i), e[i], Eigen::Vector3d::Unit(j), e[j],
                           spacing_m, &points);
            }
        }
    }
    if (scene.boxes.empty())
        for (const Eigen::Vector2d& w : scene.camera.path.waypoints) {
            const Eigen::Vector2d margin(10.0, 10.0);
            lo = lo.cwiseMin(w - margin), hi = hi.cwiseMax(w + margin);
        }
    std::vector<Eigen::Vector3f> floor;
    SampleRect({lo.x(), lo.y(), 0.0}, Eigen::Vector3d::UnitX(), hi.x() - lo.x(),
               Eigen::Vector3d::UnitY(), hi.y() - lo.y(), spacing_m, &floor);
    for (const auto& p : floor)
        if (!OverFootprint(scene.boxes, p.x(), p.y())) points.push_back(p);
    return points;
}

}  // namespace dynobs::sim
