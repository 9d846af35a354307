#pragma once
/// Where the ROS 2 messages of dynobs' results go, one topic at a time: a recording
/// (Ros2Recording, an MCAP file) or a live view (the CLI's Foxglove server, apps/foxglove_live).
/// The code that builds the messages (ResultMessages) writes to either the same way.
#include <cstdint>
#include <string>
#include <vector>

#include "dynobs_ros2/ros2_messages.hpp"
#include "dynobs_ros2/ros2_schemas.hpp"

namespace dynobs::ros2 {

/// A topic's schema and encodings, as an MCAP channel or a Foxglove channel has them.
struct MessageType {
    std::string schema_name;       ///< "sensor_msgs/msg/Image", "foxglove.Grid"
    std::string schema_encoding;   ///< "ros2msg", "jsonschema"
    std::string schema;            ///< its text; empty for ros2msg: Ros2MsgSchema(schema_name)
    std::string message_encoding;  ///< "cdr", "json"

    /// The schema text: `schema`, or the ros2msg text of schema_name.
    std::string SchemaText() const { return schema.empty() ? Ros2MsgSchema(schema_name) : schema; }
};

/// The type of a ROS 2 message M in CDR.
template <class M>
MessageType Ros2Type() {
    return {M::kTypeName, "ros2msg", "", "cdr"};
}

/// A JSON message type of `schema_name`, `schema` its JSON Schema text.
inline MessageType JsonType(const std::string& schema_name, const std::string& schema) {
    return {schema_name, "jsonschema", schema, "json"};
}

class MessageSink {
public:
    virtual ~MessageSink() = default;

    /// `bytes` (a message of `type`) on `topic` at `time_ns` [ns]; `latched`: for late joiners
    /// (/tf_static). By value: a sink that keeps the bytes takes them over.
    virtual void WriteBytes(const std::string& topic, const MessageType& type,
                            std::uint64_t time_ns, std::string bytes, bool latched) = 0;
    /// False when nothing would read `topic` now (a live view nobody subscribed to): its message
    /// need not be built. A recording wants every topic.
    virtual bool Wants(const std::string& /*topic*/) const { return true; }

    /// `msg` in CDR on `topic` at log and publish time `time_ns`.
    template <class M>
    void Write(const std::string& topic, std::uint64_t time_ns, const M& msg,
               bool latched = false) {
        const std::vector<std::uint8_t> bytes = Encode(msg);
        WriteBytes(topic, Ros2Type<M>(), time_ns, std::string(bytes.begin(), bytes.end()), latched);
    }
};

}  // namespace dynobs::ros2
