#pragma once
/// ROS 2 visualization_msgs Marker and MarkerArray as plain structs with Write/Read (CDR).
/// The definition is Humble's, with the texture and mesh-file fields (added for Humble);
/// Jazzy's only adds the constant ARROW_STRIP = 12, so both encode the same bytes.
/// Foxy and Galactic markers lack texture_resource .. mesh_file and do not decode as these.
#include <cstdint>
#include <string>
#include <vector>

#include "dynobs_ros2/ros2_messages_common.hpp"
#include "dynobs_ros2/ros2_messages_sensor.hpp"

namespace dynobs::ros2 {

struct UVCoordinate {  ///< visualization_msgs/msg/UVCoordinate: a texture coordinate
    static constexpr const char* kTypeName = "visualization_msgs/msg/UVCoordinate";
    float u{0}, v{0};
};

struct MeshFile {  ///< visualization_msgs/msg/MeshFile: an embedded mesh file
    static constexpr const char* kTypeName = "visualization_msgs/msg/MeshFile";
    std::string filename;
    std::vector<std::uint8_t> data;
};

struct Marker {
    static constexpr const char* kTypeName = "visualization_msgs/msg/Marker";
    static constexpr std::int32_t kArrow = 0, kCube = 1, kSphere = 2, kCylinder = 3, kLineStrip = 4,
                                  kLineList = 5, kCubeList = 6, kSphereList = 7, kPoints = 8,
                                  kTextViewFacing = 9, kMeshResource = 10, kTriangleList = 11;
    static constexpr std::int32_t kAdd = 0, kModify = 0, kDelete = 2, kDeleteAll = 3;
    Header header;
    std::string ns;
    std::int32_t id{0};
    std::int32_t type{0};
    std::int32_t action{0};
    Pose pose;
    Vector3 scale;
    ColorRGBA color;
    Duration lifetime;  ///< 0: forever
    bool frame_locked{false};
    std::vector<Point> points;
    std::vector<ColorRGBA> colors;
    std::string texture_resource;
    CompressedImage texture;
    std::vector<UVCoordinate> uv_coordinates;
    std::string text;
    std::string mesh_resource;
    MeshFile mesh_file;
    bool mesh_use_embedded_materials{false};
};

struct MarkerArray {
    static constexpr const char* kTypeName = "visualization_msgs/msg/MarkerArray";
    std::vector<Marker> markers;
};

void Write(CdrWriter& writer, const UVCoordinate& msg);
void Write(CdrWriter& writer, const MeshFile& msg);
void Write(CdrWriter& writer, const Marker& msg);
void Write(CdrWriter& writer, const MarkerArray& msg);

void Read(CdrReader& reader, UVCoordinate& msg);
void Read(CdrReader& reader, MeshFile& msg);
void Read(CdrReader& reader, Marker& msg);
void Read(CdrReader& reader, MarkerArray& msg);

}  // namespace dynobs::ros2
