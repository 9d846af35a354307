#pragma once
/// A readable dump of one CDR message, decoded from its `ros2msg` definitions alone
/// (ros2_schemas.hpp), not from the structs of ros2_messages_*.hpp: a second, independent
/// reading of the same bytes. Tests compare the two; tools print it; the output is JSON
/// (fields in definition order, bytes as numbers, non-finite floats as null) so that it can be
/// compared with another decoder's, e.g. @foxglove/rosmsg2-serialization's.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace dynobs::ros2 {

struct CdrDump {
    std::string json;        ///< the message as one JSON object
    std::size_t bytes_read;  ///< header included; the rest of the message is padding
};

/// InputError for bad bytes (naming the field) or a type without a known definition.
CdrDump DumpCdr(std::string_view type_name, const std::uint8_t* data, std::size_t size);

}  // namespace dynobs::ros2
