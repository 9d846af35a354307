#include "dynobs_ros2/ros2_recording.hpp"

#include <filesystem>

#include "dynobs/io/errors.hpp"
#include "dynobs_ros2/mcap_reader.hpp"

namespace dynobs::ros2 {
namespace {

namespace fs = std::filesystem;

/// rosbag2's offered_qos_profiles of one publisher as `ros2 bag record` stores it (metadata
/// version 8: policies as numbers; history 3 = unknown, as endpoint discovery reports it).
std::string QosProfiles(bool transient_local) {
    const std::string infinite = "\n    sec: 9223372036\n    nsec: 854775807";
    return "- history: 3\n  depth: 0\n  reliability: 1\n  durability: " +
           std::string(transient_local ? "1" : "2") + "\n  deadline:" + infinite +
           "\n  lifespan:" + infinite +
           "\n  liveliness: 1\n  liveliness_lease_duration:" + infinite +
           "\n  avoid_ros_namespace_conventions: false";
}

/// InputError unless `path` is free, or a recording of dynobs' own and `replace`.
void Claim(const std::string& path, bool replace) {
    std::error_code ec;
    const fs::file_status status = fs::symlink_status(path, ec);
    if (!fs::exists(status)) return;
    if (fs::is_directory(status))
        throw InputError(path + ": is a folder; the output is an MCAP file: choose another name");
    if (!IsDynobsMcap(path))
        throw InputError(path +
                         ": exists and is not an MCAP recording that dynobs wrote; dynobs never "
                         "overwrites or moves a file it did not write: choose another name");
    if (!replace)
        throw InputError(path +
                         ": exists (an MCAP recording that dynobs wrote); pass --force to "
                         "replace it");
}

const std::string& Claimed(const std::string& path, bool replace) {
    Claim(path, replace);
    return path;
}

McapWriterOptions WithProfile(const std::string& profile) {
    McapWriterOptions options;
    options.profile = profile;
    return options;
}

}  // namespace

bool IsDynobsMcap(const std::string& path) {
    try {
        McapReaderOptions options;
        options.check_data_crc = false;  // the summary's CRC and structure are checked
        return McapReader(path, options).header().library == McapWriterOptions{}.library;
    } catch (const std::exception&) {
        return false;  // not an MCAP file, or not a whole one: not ours
    }
}

Ros2Recording::Ros2Recording(const std::string& path, bool replace, const std::string& profile)
    : writer_(Claimed(path, replace), WithProfile(profile)) {}

void Ros2Recording::WriteBytes(const std::string& topic, const MessageType& type,
                               std::uint64_t time_ns, std::string bytes, bool latched) {
    auto channel = channels_.find(topic);
    if (channel == channels_.end()) {
        auto schema = schemas_.find(type.schema_name);
        if (schema == schemas_.end()) {
            schema = schemas_
                         .emplace(type.schema_name,
                                  writer_.AddSchema(type.schema_name, type.schema_encoding,
                                                    type.SchemaText()))
                         .first;
        }
        mcap::KeyValues metadata;  // rosbag2's, for the ROS 2 channels
        if (type.message_encoding == "cdr")
            metadata = {{"offered_qos_profiles", QosProfiles(latched)}, {"topic_type_hash", ""}};
        channel = channels_
                      .emplace(topic, writer_.AddChannel(topic, type.message_encoding,
                                                         schema->second, metadata))
                      .first;
    }
    writer_.Write(channel->second, 0, time_ns, time_ns, bytes);
    ++counts_[topic];
}

void Ros2Recording::Close() {
    // What appeared under the final name while the recording was written is checked again.
    std::error_code ec;
    if (fs::exists(fs::symlink_status(path(), ec)) && !IsDynobsMcap(path()))
        throw InputError(path() +
                         ": appeared while the recording was written and is not one that dynobs "
                         "wrote; nothing was written under that name");
    writer_.Close();
}

}  // namespace dynobs::ros2
