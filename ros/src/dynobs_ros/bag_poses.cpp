#include "dynobs_ros/bag_poses.hpp"

#include <console_bridge/console.h>
#include <rosbag/view.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <vector>

#include "dynobs_ros/bag_errors.hpp"
#include "dynobs_ros/conversions.hpp"

namespace dynobs::ros1 {
namespace {

/// tf2 takes time 0 as "the latest", and a simulated bag starts at 0: the buffer holds every
/// /tf stamp one second later and is asked one second later. Whole seconds are exact in ROS
/// time, and interpolation sees only differences, so the poses are those of the stamps.
constexpr std::uint32_t kShift_s = 1;

std::optional<ros::Time> Shifted(const ros::Time& t) {
    if (t.sec > std::numeric_limits<std::uint32_t>::max() - kShift_s) return std::nullopt;
    return ros::Time(t.sec + kShift_s, t.nsec);
}

/// console_bridge's level (tf2's warnings) set to none while it lives: refused transforms are
/// counted and told once, not printed one by one.
class QuietConsole {
public:
    QuietConsole() : level_(console_bridge::getLogLevel()) {
        console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
    }
    ~QuietConsole() { console_bridge::setLogLevel(level_); }

private:
    console_bridge::LogLevel level_;
};

struct BagTransform {
    geometry_msgs::TransformStamped transform;
    bool is_static;
};

std::vector<BagTransform> ReadTransforms(rosbag::Bag& bag, const std::string& where) {
    std::vector<BagTransform> out;
    ReadingBag(where, [&] {
        rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{"/tf", "/tf_static"}));
        for (const rosbag::MessageInstance& m : view) {
            const auto msg = m.instantiate<tf2_msgs::TFMessage>();
            if (!msg)
                throw InputError(where + ": topic '" + m.getTopic() + "' has type '" +
                                 m.getDataType() + "', expected tf2_msgs/TFMessage");
            for (const geometry_msgs::TransformStamped& t : msg->transforms)
                out.push_back({t, m.getTopic() == "/tf_static"});
        }
    });
    return out;
}

}  // namespace

BagPoses::BagPoses(rosbag::Bag& bag, const std::string& where) {
    std::vector<BagTransform> transforms = ReadTransforms(bag, where);
    for (const BagTransform& t : transforms) {
        if (t.is_static) continue;
        const ros::Time& stamp = t.transform.header.stamp;
        if (!first_ || stamp < *first_) first_ = stamp;
        if (!last_ || stamp > *last_) last_ = stamp;
    }
    // The cache holds the whole bag: its span of /tf stamps and one second.
    const double span_s = first_ ? ToSeconds(*last_) - ToSeconds(*first_) : 0.0;
    const double max_s = std::numeric_limits<std::int32_t>::max() / 2.0;
    buffer_ = std::make_unique<tf2::BufferCore>(ros::Duration(std::min(span_s + 1.0, max_s)));
    const QuietConsole quiet;
    for (BagTransform& t : transforms) {
        bool taken = false;
        if (const auto shifted = Shifted(t.transform.header.stamp)) {
            if (!t.is_static) t.transform.header.stamp = *shifted;
            try {
                taken = buffer_->setTransform(t.transform, "bag", t.is_static);
            } catch (const std::exception&) {  // a stamp beyond ROS time's range
                taken = false;
            }
        }
        ++(taken ? (t.is_static ? static_ : dynamic_) : refused_);
    }
}

bool BagPoses::Connects(const std::string& target, const std::string& source) const {
    std::string error;
    return buffer_->canTransform(target, source, ros::Time(0), &error);
}

BagPoses::Lookup BagPoses::At(const std::string& target, const std::string& source,
                              const ros::Time& stamp, double tolerance_s) const {
    ros::Time t = stamp;
    if (first_ && t < *first_ && ToSeconds(*first_) - ToSeconds(t) <= tolerance_s) t = *first_;
    if (last_ && t > *last_ && ToSeconds(t) - ToSeconds(*last_) <= tolerance_s) t = *last_;
    const std::optional<ros::Time> shifted = Shifted(t);
    if (!shifted) return {std::nullopt, "the stamp is beyond ROS time's range"};
    try {
        return {ToEigen(buffer_->lookupTransform(target, source, *shifted).transform), ""};
    } catch (const tf2::ExtrapolationException&) {
        // tf2's own message would tell the shifted times.
        char range[128];
        std::snprintf(range, sizeof range,
                      "the stamp is outside the times of the transforms (/tf: %.9g .. %.9g s)",
                      first_ ? ToSeconds(*first_) : 0.0, last_ ? ToSeconds(*last_) : 0.0);
        return {std::nullopt, range};
    } catch (const tf2::TransformException& e) {
        return {std::nullopt, e.what()};
    }
}

}  // namespace dynobs::ros1
