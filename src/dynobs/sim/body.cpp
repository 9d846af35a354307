#include "dynobs/sim/body.hpp"

#include <algorithm>
#include <cmath>

namespace dynobs::sim {

Primitive Centred(Shape shape, const Eigen::Vector3d& centre, const Eigen::Vector3d& size,
                  const Texture& texture) {
    Primitive p;
    p.shape = shape;
    p.T_world_shape.translation() = centre;
    p.size = size;
    p.texture = texture;
    return p;
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNominalHeightM = 1.75;  // the body proportions below are for this stature

/// Unit vector hanging straight down, swung forward (towards local +x) by angle_rad.
Eigen::Vector3d Swing(double angle_rad) { return {std::sin(angle_rad), 0.0, -std::cos(angle_rad)}; }

/// Same pattern family, one distinct pattern per body part.
Texture Part(Texture texture, std::uint32_t part) {
    texture.seed = texture.seed * 0x9E3779B1u + part;
    return texture;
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

}  // namespace

std::vector<Primitive> AgentParts(const Agent& agent, const PathSample& sample,
                                  Eigen::Vector3d* centre) {
    if (agent.kind == AgentKind::kPerson) {
        const double amp = sample.velocity.squaredNorm() > 0.0 ? 1.0 : 0.0;
        return PersonParts(agent, 2.0 * kPi * sample.distance_m / agent.stride_m, amp, centre);
    }
    *centre = Eigen::Vector3d(0.0, 0.0, 0.5 * agent.height_m);
    if (agent.object_shape == ObjectShape::kSphere) {
        // Rolling without slipping: turned about body y by distance / radius.
        const double r = 0.5 * agent.height_m;
        Primitive p =
            Centred(Shape::kEllipsoid, *centre, Eigen::Vector3d::Constant(r), agent.texture);
        p.T_world_shape.linear() =
            Eigen::AngleAxisd(sample.distance_m / r, Eigen::Vector3d::UnitY()).toRotationMatrix();
        return {p};
    }
    const Eigen::Vector3d half(0.5 * agent.footprint_m.x(), 0.5 * agent.footprint_m.y(),
                               0.5 * agent.height_m);
    return {Centred(Shape::kBox, *centre, half, agent.texture)};
}

}  // namespace dynobs::sim
