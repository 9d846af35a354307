#pragma once
/// The ROS 2 messages dynobs reads and writes in rosbag2 recordings: plain structs
/// (ros2_messages_*.hpp), their CDR encoding, and by-name access for tools and cross-checks.
///
///   std::vector<std::uint8_t> bytes = Encode(image);   // CDR_LE, header included
///   Image again = Decode<Image>(bytes);                 // InputError on bad bytes
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "dynobs_ros2/cdr.hpp"
#include "dynobs_ros2/ros2_messages_common.hpp"
#include "dynobs_ros2/ros2_messages_dynobs.hpp"
#include "dynobs_ros2/ros2_messages_nav.hpp"
#include "dynobs_ros2/ros2_messages_sensor.hpp"
#include "dynobs_ros2/ros2_messages_viz.hpp"
#include "dynobs_ros2/ros2_schemas.hpp"

namespace dynobs::ros2 {

/// One message in CDR, with its 4-byte encapsulation header (little endian unless told).
template <typename T>
std::vector<std::uint8_t> Encode(const T& msg, CdrEndian endian = CdrEndian::kLittle) {
    CdrWriter writer(endian);
    Write(writer, msg);
    return writer.Take();
}

/// One message from CDR (either endianness); InputError naming the field on bad bytes.
/// Bytes after the last field are ignored (DDS may pad a payload to 4 bytes).
template <typename T>
T Decode(const std::uint8_t* data, std::size_t size) {
    CdrReader reader(data, size, T::kTypeName);
    T msg;
    Read(reader, msg);
    return msg;
}
template <typename T>
T Decode(const std::vector<std::uint8_t>& bytes) {
    return Decode<T>(bytes.data(), bytes.size());
}

/// Whether Reencode knows `type_name` ("pkg/msg/Name" or "pkg/Name").
bool HasMessageCodec(std::string_view type_name);

/// Decodes a message of type `type_name` into its struct and encodes it again (little
/// endian): the canonical bytes of the message. InputError for bad bytes or an unknown type.
std::vector<std::uint8_t> Reencode(std::string_view type_name, const std::uint8_t* data,
                                   std::size_t size);

}  // namespace dynobs::ros2
