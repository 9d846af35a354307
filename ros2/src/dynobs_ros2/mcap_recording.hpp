#pragma once
/// A ROS 2 recording in MCAP as McapStream reads it: a bare .mcap file, or a rosbag2 folder
/// (metadata.yaml with storage_identifier mcap and its relative_file_paths, played one after the
/// other). Topics and their types (the channels' schema names) over all files; the messages of
/// some topics in log-time order file by file; each decoded as its ROS 2 type. Every problem is
/// an InputError naming the file (and record, topic or field).
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/stereo_recording.hpp"
#include "dynobs_ros2/mcap_reader.hpp"
#include "dynobs_ros2/ros2_messages.hpp"

namespace dynobs::ros2 {

/// True when `path` names a ROS 2 recording: it ends in ".mcap", is a file that starts with
/// the MCAP magic, or is a folder holding metadata.yaml.
bool IsMcapRecordingPath(const std::string& path);

/// The .mcap files of the recording at `path`, in play order; InputError for a missing path, a
/// metadata.yaml that is not rosbag2's, a storage other than mcap, rosbag2's file compression,
/// or a listed file that is missing.
std::vector<std::string> RecordingFiles(const std::string& path);

/// One message and the file it came from.
struct RecordedMessage {
    const std::string* file{nullptr};
    McapMessage message;
    const std::string& topic() const { return message.channel->topic; }
};

class McapRecording {
public:
    /// Opens every file of RecordingFiles (McapReader: footer, summary, CRCs).
    explicit McapRecording(const std::string& path);
    const std::string& path() const { return path_; }
    /// Every topic of every file with its types (the channels' schema names).
    const TopicTypes& topics() const { return topics_; }
    /// RequireTopic of the recording; also InputError when a channel of the topic has a message
    /// encoding other than cdr or a schema encoding other than ros2msg.
    std::string Require(const std::string& topic, const std::vector<std::string>& allowed,
                        const std::string& role) const;
    /// Starts the messages of `topics` over, from the first file.
    void Select(const std::set<std::string>& topics);
    /// The next message of the selected topics: log-time order within a file, the files in
    /// order; nullopt after the last.
    std::optional<RecordedMessage> Next();

    /// The message as T; InputError "FILE: topic 'T' at log time S: CDR: ..." for bad bytes.
    template <typename T>
    T Decode(const RecordedMessage& m) const {
        try {
            const std::string& data = m.message.data;
            return ros2::Decode<T>(reinterpret_cast<const std::uint8_t*>(data.data()),
                                   data.size());
        } catch (const InputError& e) {
            throw InputError(Where(m) + ": " + e.what());
        }
    }
    /// "FILE: topic 'T' at log time S s".
    static std::string Where(const RecordedMessage& m);

private:
    std::string path_;
    std::vector<std::string> files_;
    std::vector<McapReader> readers_;
    TopicTypes topics_;
    size_t current_{0};
};

}  // namespace dynobs::ros2
