/// Where the paths of scene.hpp put the camera and the agents at a time: SamplePath (waypoints,
/// speeds, start delay and waits) and SampleAgent (a standing heading, or a push by a person).
#include <algorithm>
#include <cmath>

#include "dynobs/sim/scene.hpp"

namespace dynobs::sim {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

/// Heading of the first segment of non-zero length (0 when there is none).
double FirstHeading(const std::vector<Eigen::Vector2d>& w) {
    for (size_t i = 0; i + 1 < w.size(); ++i) {
        const Eigen::Vector2d segment = w[i + 1] - w[i];
        const double length = segment.norm();
        if (length <= 0.0) continue;
        const Eigen::Vector2d dir = segment / length;
        return std::atan2(dir.y(), dir.x());
    }
    return 0.0;
}

double WaitAt(const Path& path, size_t i) { return path.waits_s.empty() ? 0.0 : path.waits_s[i]; }

/// The agent's own path with its standing heading.
PathSample SampleOwnPath(const Agent& agent, double time_s) {
    PathSample s = SamplePath(agent.path, time_s);
    if (agent.heading_deg && s.velocity.isZero(0.0)) s.yaw_rad = *agent.heading_deg * kDegToRad;
    return s;
}

/// Held: offset in her body frame, her heading and velocity (her heading is piecewise
/// constant, so the offset adds no velocity between her steps of heading).
PathSample Held(const PathSample& person, const PushSpec& push) {
    PathSample s = person;
    s.position += Eigen::Rotation2Dd(person.yaw_rad) * push.offset_m;
    return s;
}

/// Coasting dt_s after release from `released`: x(t) = x_r + v_r tau (1 - e^(-t/tau)),
/// v(t) = v_r e^(-t/tau), the exact derivative; tau 0 stops at once.
PathSample Coasting(const PathSample& released, double dt_s, double tau_s) {
    PathSample s = released;
    s.velocity.setZero();
    if (tau_s <= 0.0) return s;
    const double decay = std::exp(-dt_s / tau_s), gone = tau_s * (1.0 - decay);
    s.position += gone * released.velocity;
    s.distance_m += gone * released.velocity.norm();
    s.velocity = decay * released.velocity;
    return s;
}

}  // namespace

PathSample SamplePath(const Path& path, double time_s) {
    const auto& w = path.waypoints;
    PathSample s;
    s.position = w.front();
    s.yaw_rad = FirstHeading(w);
    const double start_s = path.start_delay_s + WaitAt(path, 0);
    const bool started = time_s >= start_s;
    double remaining_s = std::max(0.0, time_s - start_s);
    for (size_t i = 0; i + 1 < w.size(); ++i) {
        const Eigen::Vector2d segment = w[i + 1] - w[i];
        const double length = segment.norm();
        if (length > 0.0) {
            const Eigen::Vector2d dir = segment / length;
            const double speed =
                path.segment_speeds_mps.empty() ? path.speed_mps : path.segment_speeds_mps[i];
            s.yaw_rad = std::atan2(dir.y(), dir.x());
            const double travelled = speed * remaining_s;
            if (travelled < length) {
                s.position = w[i] + travelled * dir;
                s.distance_m += travelled;
                if (started) s.velocity = speed * dir;
                return s;
            }
            remaining_s -= length / speed;
            s.distance_m += length;
        }
        const double wait_s = WaitAt(path, i + 1);
        if (wait_s > 0.0 && remaining_s < wait_s) {  // standing at waypoint i + 1
            s.position = w[i + 1];
            return s;
        }
        if (wait_s > 0.0) remaining_s -= wait_s;
    }
    s.position = w.back();
    return s;
}

PathSample SampleAgent(const std::vector<Agent>& agents, size_t i, double time_s) {
    const Agent& agent = agents[i];
    const PushSpec& push = agent.pushed_by;
    if (push.agent < 0) return SampleOwnPath(agent, time_s);
    const Agent& person = agents[static_cast<size_t>(push.agent)];
    if (time_s < push.release_s) return Held(SampleOwnPath(person, time_s), push);
    const PathSample released = Held(SampleOwnPath(person, push.release_s), push);
    return Coasting(released, time_s - push.release_s, push.coast_tau_s);
}

}  // namespace dynobs::sim
