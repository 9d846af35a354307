#pragma once
/// The transforms of a bag (/tf and /tf_static, tf2_msgs/TFMessage or tf/tfMessage) in one
/// tf2::BufferCore that holds the whole bag, so that a frame's pose is looked up at its stamp as
/// tf2_ros would have looked it up live, with no roscore.
#include <ros/time.h>
#include <rosbag/bag.h>
#include <tf2/buffer_core.h>

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>

namespace dynobs::ros1 {

class BagPoses {
public:
    /// Reads every /tf and /tf_static message of `bag`; `where` ("BAG") names it in errors.
    /// Throws InputError for a message that cannot be read; transforms that tf2 refuses (NaN,
    /// a frame its own parent, a quaternion far from unit length) are counted, not errors.
    BagPoses(rosbag::Bag& bag, const std::string& where);

    /// True when tf connects the two frames at some time.
    bool Connects(const std::string& target, const std::string& source) const;

    struct Lookup {
        std::optional<Eigen::Isometry3d> T_target_source;
        std::string error;  ///< tf2's reason when there is no transform
    };
    /// T_target_source at `stamp`; a stamp at most tolerance_s before the first or after the
    /// last /tf stamp takes that end's transform.
    Lookup At(const std::string& target, const std::string& source, const ros::Time& stamp,
              double tolerance_s) const;

    size_t dynamic_transforms() const { return dynamic_; }
    size_t static_transforms() const { return static_; }
    size_t refused_transforms() const { return refused_; }

private:
    std::unique_ptr<tf2::BufferCore> buffer_;
    std::optional<ros::Time> first_, last_;  ///< the range of the /tf stamps
    size_t dynamic_{0}, static_{0}, refused_{0};
};

}  // namespace dynobs::ros1
