#pragma once
/// dynobs_msgs (ros/dynobs_msgs/msg/*.msg) for ROS 2: the same fields; a ROS 1 `time` in the
/// header becomes builtin_interfaces/Time through std_msgs/Header.
#include <array>
#include <cstdint>
#include <vector>

#include "dynobs_ros2/ros2_messages_common.hpp"

namespace dynobs::ros2 {

struct TrackedObject {  ///< one tracked object, in the array's header frame (the world)
    static constexpr const char* kTypeName = "dynobs_msgs/msg/TrackedObject";
    static constexpr std::uint8_t kStatic = 0, kDynamic = 1, kUncertain = 2, kPerson = 3;
    std::int32_t id{0};
    std::uint8_t object_class{0};
    Point position;                       ///< [m]
    Vector3 velocity;                     ///< [m/s]
    std::array<double, 16> covariance{};  ///< Kalman state (x, y, vx, vy), row-major
    Point box_min;
    Point box_max;
    std::uint32_t point_count{0};
    bool lost{false};
};

struct TrackedObjectArray {
    static constexpr const char* kTypeName = "dynobs_msgs/msg/TrackedObjectArray";
    Header header;
    std::vector<TrackedObject> objects;
};

struct ImageBox {  ///< a box in the rectified left image [px]
    static constexpr const char* kTypeName = "dynobs_msgs/msg/ImageBox";
    float x{0}, y{0}, width{0}, height{0};
    float score{0};  ///< [0, 1]
};

struct ImageBoxArray {
    static constexpr const char* kTypeName = "dynobs_msgs/msg/ImageBoxArray";
    Header header;
    std::vector<ImageBox> boxes;
};

void Write(CdrWriter& writer, const TrackedObject& msg);
void Write(CdrWriter& writer, const TrackedObjectArray& msg);
void Write(CdrWriter& writer, const ImageBox& msg);
void Write(CdrWriter& writer, const ImageBoxArray& msg);

void Read(CdrReader& reader, TrackedObject& msg);
void Read(CdrReader& reader, TrackedObjectArray& msg);
void Read(CdrReader& reader, ImageBox& msg);
void Read(CdrReader& reader, ImageBoxArray& msg);

}  // namespace dynobs::ros2
