#pragma once
/// ROS 2 builtin_interfaces, std_msgs and geometry_msgs messages as plain structs, with their
/// CDR encoding (Write) and decoding (Read). Field names and order are those of the .msg files
/// of ROS 2 Humble (the same in Jazzy); kTypeName is the name rosbag2 records ("pkg/msg/Name").
#include <array>
#include <cstdint>
#include <string>

#include "dynobs_ros2/cdr.hpp"

namespace dynobs::ros2 {

struct Time {  ///< builtin_interfaces/msg/Time: seconds and nanoseconds since the epoch
    static constexpr const char* kTypeName = "builtin_interfaces/msg/Time";
    std::int32_t sec{0};
    std::uint32_t nanosec{0};
};

struct Duration {  ///< builtin_interfaces/msg/Duration
    static constexpr const char* kTypeName = "builtin_interfaces/msg/Duration";
    std::int32_t sec{0};
    std::uint32_t nanosec{0};
};

struct Header {  ///< std_msgs/msg/Header (ROS 2: no seq)
    static constexpr const char* kTypeName = "std_msgs/msg/Header";
    Time stamp;
    std::string frame_id;
};

struct ColorRGBA {  ///< std_msgs/msg/ColorRGBA, components in [0, 1]
    static constexpr const char* kTypeName = "std_msgs/msg/ColorRGBA";
    float r{0}, g{0}, b{0}, a{0};
};

struct Point {
    static constexpr const char* kTypeName = "geometry_msgs/msg/Point";
    double x{0}, y{0}, z{0};
};

struct Vector3 {
    static constexpr const char* kTypeName = "geometry_msgs/msg/Vector3";
    double x{0}, y{0}, z{0};
};

struct Quaternion {  ///< defaults to the identity, as the ROS 2 definition does
    static constexpr const char* kTypeName = "geometry_msgs/msg/Quaternion";
    double x{0}, y{0}, z{0}, w{1};
};

struct Pose {
    static constexpr const char* kTypeName = "geometry_msgs/msg/Pose";
    Point position;
    Quaternion orientation;
};

struct Transform {
    static constexpr const char* kTypeName = "geometry_msgs/msg/Transform";
    Vector3 translation;
    Quaternion rotation;
};

struct TransformStamped {  ///< the pose of child_frame_id in header.frame_id
    static constexpr const char* kTypeName = "geometry_msgs/msg/TransformStamped";
    Header header;
    std::string child_frame_id;
    Transform transform;
};

struct PoseWithCovariance {  ///< covariance row-major over (x, y, z, rot x, rot y, rot z)
    static constexpr const char* kTypeName = "geometry_msgs/msg/PoseWithCovariance";
    Pose pose;
    std::array<double, 36> covariance{};
};

struct Twist {
    static constexpr const char* kTypeName = "geometry_msgs/msg/Twist";
    Vector3 linear;
    Vector3 angular;
};

struct TwistWithCovariance {
    static constexpr const char* kTypeName = "geometry_msgs/msg/TwistWithCovariance";
    Twist twist;
    std::array<double, 36> covariance{};
};

void Write(CdrWriter& writer, const Time& msg);
void Write(CdrWriter& writer, const Duration& msg);
void Write(CdrWriter& writer, const Header& msg);
void Write(CdrWriter& writer, const ColorRGBA& msg);
void Write(CdrWriter& writer, const Point& msg);
void Write(CdrWriter& writer, const Vector3& msg);
void Write(CdrWriter& writer, const Quaternion& msg);
void Write(CdrWriter& writer, const Pose& msg);
void Write(CdrWriter& writer, const Transform& msg);
void Write(CdrWriter& writer, const TransformStamped& msg);
void Write(CdrWriter& writer, const PoseWithCovariance& msg);
void Write(CdrWriter& writer, const Twist& msg);
void Write(CdrWriter& writer, const TwistWithCovariance& msg);

void Read(CdrReader& reader, Time& msg);
void Read(CdrReader& reader, Duration& msg);
void Read(CdrReader& reader, Header& msg);
void Read(CdrReader& reader, ColorRGBA& msg);
void Read(CdrReader& reader, Point& msg);
void Read(CdrReader& reader, Vector3& msg);
void Read(CdrReader& reader, Quaternion& msg);
void Read(CdrReader& reader, Pose& msg);
void Read(CdrReader& reader, Transform& msg);
void Read(CdrReader& reader, TransformStamped& msg);
void Read(CdrReader& reader, PoseWithCovariance& msg);
void Read(CdrReader& reader, Twist& msg);
void Read(CdrReader& reader, TwistWithCovariance& msg);

}  // namespace dynobs::ros2
