#pragma once
/// ROS 2 tf2_msgs and nav_msgs messages (Humble = Jazzy) as plain structs with Write/Read (CDR).
#include <cstdint>
#include <string>
#include <vector>

#include "dynobs_ros2/ros2_messages_common.hpp"

namespace dynobs::ros2 {

struct TFMessage {  ///< tf2_msgs/msg/TFMessage: what /tf and /tf_static carry
    static constexpr const char* kTypeName = "tf2_msgs/msg/TFMessage";
    std::vector<TransformStamped> transforms;
};

struct Odometry {  ///< pose in header.frame_id, twist in child_frame_id
    static constexpr const char* kTypeName = "nav_msgs/msg/Odometry";
    Header header;
    std::string child_frame_id;
    PoseWithCovariance pose;
    TwistWithCovariance twist;
};

struct MapMetaData {
    static constexpr const char* kTypeName = "nav_msgs/msg/MapMetaData";
    Time map_load_time;
    float resolution{0};  ///< [m/cell]
    std::uint32_t width{0};
    std::uint32_t height{0};
    Pose origin;  ///< the pose of cell (0, 0)'s corner in the map frame
};

struct OccupancyGrid {  ///< row-major, 0-100 occupancy probability [%], -1 unknown
    static constexpr const char* kTypeName = "nav_msgs/msg/OccupancyGrid";
    Header header;
    MapMetaData info;
    std::vector<std::int8_t> data;
};

void Write(CdrWriter& writer, const TFMessage& msg);
void Write(CdrWriter& writer, const Odometry& msg);
void Write(CdrWriter& writer, const MapMetaData& msg);
void Write(CdrWriter& writer, const OccupancyGrid& msg);

void Read(CdrReader& reader, TFMessage& msg);
void Read(CdrReader& reader, Odometry& msg);
void Read(CdrReader& reader, MapMetaData& msg);
void Read(CdrReader& reader, OccupancyGrid& msg);

}  // namespace dynobs::ros2
