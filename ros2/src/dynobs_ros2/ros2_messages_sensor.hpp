#pragma once
/// ROS 2 sensor_msgs messages (Humble = Jazzy) as plain structs with Write/Read (CDR).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "dynobs_ros2/ros2_messages_common.hpp"

namespace dynobs::ros2 {

struct Image {  ///< sensor_msgs/msg/Image: `height` rows of `step` bytes
    static constexpr const char* kTypeName = "sensor_msgs/msg/Image";
    Header header;
    std::uint32_t height{0};
    std::uint32_t width{0};
    std::string encoding;  ///< e.g. "mono8", "bgr8", "16UC1"
    std::uint8_t is_bigendian{0};
    std::uint32_t step{0};  ///< bytes per row
    std::vector<std::uint8_t> data;
};

struct CompressedImage {
    static constexpr const char* kTypeName = "sensor_msgs/msg/CompressedImage";
    Header header;
    std::string format;  ///< "jpeg", "png", or e.g. "bgr8; jpeg compressed bgr8"
    std::vector<std::uint8_t> data;
};

struct RegionOfInterest {
    static constexpr const char* kTypeName = "sensor_msgs/msg/RegionOfInterest";
    std::uint32_t x_offset{0};
    std::uint32_t y_offset{0};
    std::uint32_t height{0};
    std::uint32_t width{0};
    bool do_rectify{false};
};

struct CameraInfo {  ///< ROS 2 names the matrices d, k, r, p (ROS 1: D, K, R, P)
    static constexpr const char* kTypeName = "sensor_msgs/msg/CameraInfo";
    Header header;
    std::uint32_t height{0};
    std::uint32_t width{0};
    std::string distortion_model;  ///< "plumb_bob", "rational_polynomial", "equidistant"
    std::vector<double> d;
    std::array<double, 9> k{};   ///< intrinsics, row-major
    std::array<double, 9> r{};   ///< rectification rotation
    std::array<double, 12> p{};  ///< projection, 3x4 row-major
    std::uint32_t binning_x{0};
    std::uint32_t binning_y{0};
    RegionOfInterest roi;
};

struct PointField {
    static constexpr const char* kTypeName = "sensor_msgs/msg/PointField";
    static constexpr std::uint8_t kInt8 = 1, kUint8 = 2, kInt16 = 3, kUint16 = 4, kInt32 = 5,
                                  kUint32 = 6, kFloat32 = 7, kFloat64 = 8;
    std::string name;
    std::uint32_t offset{0};  ///< bytes from the start of the point
    std::uint8_t datatype{0};
    std::uint32_t count{0};
};

struct PointCloud2 {
    static constexpr const char* kTypeName = "sensor_msgs/msg/PointCloud2";
    Header header;
    std::uint32_t height{0};
    std::uint32_t width{0};
    std::vector<PointField> fields;
    bool is_bigendian{false};
    std::uint32_t point_step{0};
    std::uint32_t row_step{0};
    std::vector<std::uint8_t> data;
    bool is_dense{false};
};

void Write(CdrWriter& writer, const Image& msg);
void Write(CdrWriter& writer, const CompressedImage& msg);
void Write(CdrWriter& writer, const RegionOfInterest& msg);
void Write(CdrWriter& writer, const CameraInfo& msg);
void Write(CdrWriter& writer, const PointField& msg);
void Write(CdrWriter& writer, const PointCloud2& msg);

void Read(CdrReader& reader, Image& msg);
void Read(CdrReader& reader, CompressedImage& msg);
void Read(CdrReader& reader, RegionOfInterest& msg);
void Read(CdrReader& reader, CameraInfo& msg);
void Read(CdrReader& reader, PointField& msg);
void Read(CdrReader& reader, PointCloud2& msg);

}  // namespace dynobs::ros2
