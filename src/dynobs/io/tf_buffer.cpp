#include "dynobs/io/tf_buffer.hpp"

#include <cmath>
#include <cstdio>
#include <set>

namespace dynobs {
namespace {

Eigen::Isometry3d PoseOf(const Eigen::Vector3d& t, const Eigen::Quaterniond& q) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = q.toRotationMatrix();
    T.translation() = t;
    return T;
}

std::string SecondsText(std::int64_t ns) {
    char text[48];
    std::snprintf(text, sizeof text, "%.9g", static_cast<double>(ns) * 1e-9);
    return text;
}

bool Finite(const StampedTransform& t) {
    return t.translation.allFinite() && t.rotation.coeffs().allFinite();
}

}  // namespace

bool TfBuffer::Add(const StampedTransform& t, bool is_static) {
    const bool taken = Accept(t, is_static);
    ++(taken ? (is_static ? static_ : dynamic_) : refused_);
    return taken;
}

bool TfBuffer::Accept(const StampedTransform& t, bool is_static) {
    if (t.parent.empty() || t.child.empty() || t.parent == t.child || !Finite(t)) return false;
    if (std::abs(t.rotation.squaredNorm() - 1.0) > 0.01) return false;  // tf2's bound
    StampedTransform unit = t;
    unit.rotation.normalize();
    const auto it = edges_.find(t.child);
    if (it != edges_.end()) {
        Edge& edge = it->second;
        if (edge.parent != t.parent || edge.is_static != is_static) return false;
        if (is_static) {  // a static transform published again replaces the first
            edge.samples.clear();
        } else if (edge.samples.count(t.stamp_ns)) {
            return false;
        }
        edge.samples.emplace(t.stamp_ns, unit);
        return true;
    }
    if (IsAncestor(t.child, t.parent)) return false;  // a loop
    Edge edge{t.parent, is_static, {}};
    edge.samples.emplace(t.stamp_ns, unit);
    edges_.emplace(t.child, std::move(edge));
    return true;
}

bool TfBuffer::IsAncestor(const std::string& frame, const std::string& of) const {
    std::string cur = of;
    for (size_t steps = 0; steps <= edges_.size(); ++steps) {
        if (cur == frame) return true;
        const auto it = edges_.find(cur);
        if (it == edges_.end()) return false;
        cur = it->second.parent;
    }
    return false;
}

bool TfBuffer::Connects(const std::string& target, const std::string& source) const {
    if (target == source) return true;
    std::set<std::string> up;  // source and its ancestors
    for (std::string cur = source;;) {
        up.insert(cur);
        const auto it = edges_.find(cur);
        if (it == edges_.end()) break;
        cur = it->second.parent;
    }
    for (std::string cur = target;;) {
        if (up.count(cur)) return edges_.count(target) > 0 || edges_.count(source) > 0;
        const auto it = edges_.find(cur);
        if (it == edges_.end()) return false;
        cur = it->second.parent;
    }
}

std::optional<Eigen::Isometry3d> TfBuffer::EdgeAt(const std::string& child, const Edge& edge,
                                                  std::int64_t stamp, double tolerance_s,
                                                  std::string& error) const {
    const auto& samples = edge.samples;
    const StampedTransform& first = samples.begin()->second;
    const StampedTransform& last = samples.rbegin()->second;
    if (edge.is_static) return PoseOf(first.translation, first.rotation);
    const auto near_end = [&](std::int64_t end) {
        return std::abs(static_cast<double>(stamp - end)) * 1e-9 <= tolerance_s;
    };
    if (stamp <= first.stamp_ns || stamp >= last.stamp_ns) {
        const StampedTransform& end = stamp <= first.stamp_ns ? first : last;
        if (stamp == end.stamp_ns || near_end(end.stamp_ns))
            return PoseOf(end.translation, end.rotation);
        error = "the stamp " + SecondsText(stamp) + " s is outside the times of the transforms '" +
                edge.parent + "' -> '" + child + "' (" + SecondsText(first.stamp_ns) + " .. " +
                SecondsText(last.stamp_ns) + " s)";
        return std::nullopt;
    }
    const auto after = samples.lower_bound(stamp);
    const StampedTransform& b = after->second;
    if (b.stamp_ns == stamp) return PoseOf(b.translation, b.rotation);
    const StampedTransform& a = std::prev(after)->second;
    const double r = static_cast<double>(stamp - a.stamp_ns) /
                     static_cast<double>(b.stamp_ns - a.stamp_ns);
    return PoseOf(a.translation + r * (b.translation - a.translation),
                  a.rotation.slerp(r, b.rotation));
}

std::optional<Eigen::Isometry3d> TfBuffer::ChainAt(const std::string& ancestor, std::string frame,
                                                   std::int64_t stamp, double tolerance_s,
                                                   std::string& error) const {
    std::optional<Eigen::Isometry3d> T_ancestor_frame;  // none: the identity
    while (frame != ancestor) {
        const Edge& edge = edges_.at(frame);
        const std::optional<Eigen::Isometry3d> T_parent_child =
            EdgeAt(frame, edge, stamp, tolerance_s, error);
        if (!T_parent_child) return std::nullopt;
        T_ancestor_frame =
            T_ancestor_frame ? Eigen::Isometry3d(*T_parent_child * *T_ancestor_frame)
                             : *T_parent_child;
        frame = edge.parent;
    }
    return T_ancestor_frame ? *T_ancestor_frame : Eigen::Isometry3d::Identity();
}

TfBuffer::Lookup TfBuffer::At(const std::string& target, const std::string& source,
                              std::int64_t stamp_ns, double tolerance_s) const {
    if (!Connects(target, source))
        return {std::nullopt, "'" + target + "' and '" + source +
                                  "' are not connected by the transforms (" +
                                  (edges_.count(source) || edges_.count(target)
                                       ? std::string("two trees")
                                       : std::string("neither frame is known")) +
                                  ")"};
    if (target == source) return {Eigen::Isometry3d::Identity(), ""};
    std::set<std::string> up;
    for (std::string cur = source;; cur = edges_.at(cur).parent) {
        up.insert(cur);
        if (!edges_.count(cur)) break;
    }
    std::string common = target;
    while (!up.count(common)) common = edges_.at(common).parent;
    std::string error;
    const auto T_common_source = ChainAt(common, source, stamp_ns, tolerance_s, error);
    if (!T_common_source) return {std::nullopt, error};
    if (common == target) return {*T_common_source, ""};
    const auto T_common_target = ChainAt(common, target, stamp_ns, tolerance_s, error);
    if (!T_common_target) return {std::nullopt, error};
    return {Eigen::Isometry3d(T_common_target->inverse(Eigen::Isometry) * *T_common_source), ""};
}

}  // namespace dynobs
