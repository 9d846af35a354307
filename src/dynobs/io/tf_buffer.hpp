#pragma once
/// A tree of coordinate frames over time, as tf2's BufferCore holds /tf and /tf_static, free of
/// ROS (ROS 2 recordings are read without ROS 1's tf2): each frame has one parent; a dynamic
/// edge is looked up at a stamp by linear interpolation of the translation and slerp of the
/// rotation between the two stamps around it, a static edge at any time. Transforms that tf2
/// refuses are refused here too and counted: a non-finite value, a quaternion far from unit
/// length, a frame its own parent (or its own ancestor), a second parent, an edge both static and
/// dynamic, a repeated stamp.
#include <cstdint>
#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>

namespace dynobs {

/// One transform: the pose of `child` in `parent` (T_parent_child) at `stamp_ns` [ns].
struct StampedTransform {
    std::string parent, child;
    std::int64_t stamp_ns{0};
    Eigen::Vector3d translation{Eigen::Vector3d::Zero()};
    Eigen::Quaterniond rotation{Eigen::Quaterniond::Identity()};
};

class TfBuffer {
public:
    /// Adds `t` (static: valid at every time). False, and counted as refused, for what the
    /// header lists; the quaternion is normalised when |q|^2 is within 0.01 of 1 (as tf2).
    bool Add(const StampedTransform& t, bool is_static);

    /// True when `target` and `source` are in one tree (a lookup may still fail in time).
    bool Connects(const std::string& target, const std::string& source) const;

    struct Lookup {
        std::optional<Eigen::Isometry3d> T_target_source;
        std::string error;  ///< why there is no transform
    };
    /// T_target_source at `stamp_ns` through the chain of frames. At a stamp of an edge the
    /// edge's own transform; between two, interpolated; before the first or after the last
    /// stamp of an edge by at most `tolerance_s`, that end's transform; else an error.
    Lookup At(const std::string& target, const std::string& source, std::int64_t stamp_ns,
              double tolerance_s) const;

    size_t dynamic_transforms() const { return dynamic_; }
    size_t static_transforms() const { return static_; }
    size_t refused_transforms() const { return refused_; }

private:
    struct Edge {
        std::string parent;
        bool is_static{false};
        std::map<std::int64_t, StampedTransform> samples;  ///< by stamp; one for a static edge
    };
    bool Accept(const StampedTransform& t, bool is_static);
    bool IsAncestor(const std::string& frame, const std::string& of) const;
    std::optional<Eigen::Isometry3d> EdgeAt(const std::string& child, const Edge& edge,
                                            std::int64_t stamp_ns, double tolerance_s,
                                            std::string& error) const;
    std::optional<Eigen::Isometry3d> ChainAt(const std::string& ancestor, std::string frame,
                                             std::int64_t stamp_ns, double tolerance_s,
                                             std::string& error) const;

    std::map<std::string, Edge> edges_;  ///< by child frame
    size_t dynamic_{0}, static_{0}, refused_{0};
};

}  // namespace dynobs
