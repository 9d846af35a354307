#include "dynobs_ros2/mcap_recording.hpp"

#include <cstdio>
#include <filesystem>

#include "dynobs/io/file_magic.hpp"
#include "dynobs/io/yaml_file.hpp"

namespace dynobs::ros2 {
namespace {

namespace fs = std::filesystem;

/// A value of metadata.yaml's mapping, "" where it is absent or null.
std::string Text(const YAML::Node& info, const char* key) {
    const YAML::Node node = info[key];
    return node && !node.IsNull() ? node.as<std::string>() : std::string();
}

/// A file of relative_file_paths: relative to the folder (rosbag2 since Galactic) or, as Foxy
/// wrote them, to the folder's parent ("bag/bag_0.mcap").
fs::path ListedFile(const fs::path& dir, const std::string& relative) {
    std::error_code ec;
    const fs::path inside = dir / relative;
    if (fs::is_regular_file(inside, ec)) return inside;
    const fs::path beside = dir.parent_path() / relative;
    return fs::is_regular_file(beside, ec) ? beside : inside;
}

std::vector<std::string> FilesOfMetadata(const fs::path& dir, const std::string& name) {
    const YAML::Node root = LoadYamlFile(name);
    try {
        const YAML::Node info = root["rosbag2_bagfile_information"];
        if (!info || !info.IsMap())
            throw InputError(name + ": no 'rosbag2_bagfile_information' mapping: not the "
                                    "metadata of a rosbag2 recording");
        const std::string storage = Text(info, "storage_identifier");
        if (storage != "mcap")
            throw InputError(name + ": field 'storage_identifier': '" + storage +
                             "', and only mcap recordings are read (`ros2 bag convert` makes an "
                             "mcap copy of a sqlite3 one)");
        const std::string compression = Text(info, "compression_format");
        if (!compression.empty())
            throw InputError(name + ": field 'compression_format': '" + compression +
                             "': rosbag2's file compression is not read (MCAP's own chunk "
                             "compression is: record with --storage-preset-profile)");
        const YAML::Node files = info["relative_file_paths"];
        if (!files || !files.IsSequence() || files.size() == 0)
            throw InputError(name + ": field 'relative_file_paths': the list of the recording's "
                                    "files is missing or empty");
        std::vector<std::string> out;
        for (const YAML::Node& f : files) {
            const fs::path file = ListedFile(dir, f.as<std::string>());
            std::error_code ec;
            if (!fs::is_regular_file(file, ec))
                throw InputError(name + ": field 'relative_file_paths': " + file.string() +
                                 " is not a file");
            out.push_back(file.string());
        }
        return out;
    } catch (const YAML::Exception& e) {
        throw InputError(name + ": " + e.what());
    }
}

}  // namespace

bool IsMcapRecordingPath(const std::string& path) {
    const std::string ext = ".mcap";
    if (path.size() >= ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0)
        return true;
    std::error_code ec;
    if (fs::is_directory(path, ec)) return fs::exists(fs::path(path) / "metadata.yaml", ec);
    return StartsWithMagic(path, mcap::kMagic);
}

std::vector<std::string> RecordingFiles(const std::string& path) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw InputError(path + ": not found");
    if (!fs::is_directory(path, ec)) return {path};
    const fs::path metadata = fs::path(path) / "metadata.yaml";
    if (!fs::exists(metadata, ec))
        throw InputError(path + ": a folder without metadata.yaml, so not a rosbag2 recording");
    return FilesOfMetadata(path, metadata.string());
}

McapRecording::McapRecording(const std::string& path) : path_(path), files_(RecordingFiles(path)) {
    for (const std::string& file : files_) {
        readers_.emplace_back(file);
        const McapReader& r = readers_.back();
        for (const auto& [id, channel] : r.channels()) {
            const auto schema = r.schemas().find(channel.schema_id);
            topics_[channel.topic].insert(schema == r.schemas().end() ? "" : schema->second.name);
        }
    }
}

std::string McapRecording::Require(const std::string& topic,
                                   const std::vector<std::string>& allowed,
                                   const std::string& role) const {
    const std::string type = RequireTopic(topics_, path_, topic, allowed, role, "recording");
    for (size_t i = 0; i < readers_.size(); ++i)
        for (const auto& [id, channel] : readers_[i].channels()) {
            if (channel.topic != topic) continue;
            if (channel.message_encoding != "cdr")
                throw InputError(files_[i] + ": topic '" + topic + "': message encoding '" +
                                 channel.message_encoding +
                                 "', expected cdr (the ROS 2 serialization)");
            const std::string& encoding = readers_[i].schemas().at(channel.schema_id).encoding;
            if (encoding != "ros2msg")
                throw InputError(files_[i] + ": topic '" + topic + "': schema encoding '" +
                                 encoding + "', expected ros2msg");
        }
    return type;
}

void McapRecording::Select(const std::set<std::string>& topics) {
    for (McapReader& r : readers_) r.Select(topics);
    current_ = 0;
}

std::optional<RecordedMessage> McapRecording::Next() {
    for (; current_ < readers_.size(); ++current_)
        if (std::optional<McapMessage> m = readers_[current_].Next())
            return RecordedMessage{&files_[current_], std::move(*m)};
    return std::nullopt;
}

std::string McapRecording::Where(const RecordedMessage& m) {
    char time[48];
    std::snprintf(time, sizeof time, "%.9f", static_cast<double>(m.message.log_time_ns) * 1e-9);
    return *m.file + ": topic '" + m.topic() + "' at log time " + time + " s";
}

}  // namespace dynobs::ros2
