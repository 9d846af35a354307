#pragma once
/// A ROS 2 recording that dynobs writes (`dynobs sim --mcap`, `dynobs run --out-mcap`): an MCAP
/// file as `ros2 bag record -s mcap` makes it (profile ros2, ros2msg schemas as rosbag2 stores
/// them, CDR messages, zstd chunks with message indexes, the summary), on McapWriter. The output
/// policy of the ROS 1 bags (ros/src/dynobs_ros/bag_file.hpp): dynobs replaces only a recording
/// it wrote itself, and only when told to (--force); any other file is refused, never
/// overwritten or moved. Written under a hidden partial name and renamed when complete.
#include <cstdint>
#include <map>
#include <string>

#include "dynobs_ros2/mcap_writer.hpp"
#include "dynobs_ros2/message_sink.hpp"
#include "dynobs_ros2/ros2_messages.hpp"

namespace dynobs::ros2 {

/// True when `path` is a whole MCAP file whose header says dynobs wrote it (library "dynobs",
/// McapWriterOptions' default).
bool IsDynobsMcap(const std::string& path);

class Ros2Recording : public MessageSink {
public:
    /// Claims `path`: a new name, or a recording dynobs wrote (IsDynobsMcap) when `replace`;
    /// else InputError naming it. `profile`: the header's ("ros2"; "" for a file of Foxglove's
    /// JSON schemas, which the ros2 profile does not admit).
    Ros2Recording(const std::string& path, bool replace, const std::string& profile = "ros2");

    /// A message on `topic` at log and publish time `time_ns`, sequence 0 (as rosbag2 writes).
    /// The first message of a topic adds its channel (and its type's schema) with rosbag2's
    /// metadata for CDR channels: offered_qos_profiles reliable and volatile, or transient local
    /// when `latched` (/tf_static), and an empty topic_type_hash.
    void WriteBytes(const std::string& topic, const MessageType& type, std::uint64_t time_ns,
                    std::string bytes, bool latched) override;
    /// Completes the recording under its name; InputError if a file that dynobs did not write
    /// appeared there meanwhile, or the file cannot be written.
    void Close();
    const std::string& path() const { return writer_.path(); }
    /// Messages written so far per topic.
    const std::map<std::string, std::uint64_t>& counts() const { return counts_; }

private:
    McapWriter writer_;
    std::map<std::string, std::uint16_t> schemas_, channels_;
    std::map<std::string, std::uint64_t> counts_;
};

}  // namespace dynobs::ros2
