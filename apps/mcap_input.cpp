#include "mcap_input.hpp"

#include "bag_io.hpp"
#include "dynobs_ros2/mcap_recording.hpp"
#include "dynobs_ros2/mcap_stream.hpp"

namespace dynobs::cli {

bool IsMcapPath(const std::string& path) { return ros2::IsMcapRecordingPath(path); }

std::unique_ptr<FrameStream> OpenMcapStream(const std::string& path, const Args& args) {
    ros2::McapOptions o;
    static_cast<RecordingOptions&>(o) = RecordingOptionsFrom(args);
    o.odom_topic = args.Get("odom-topic", o.odom_topic);
    return std::make_unique<ros2::McapStream>(path, o);
}

std::string McapPassSummary(const FrameStream& stream) {
    const auto* recording = dynamic_cast<const ros2::McapStream*>(&stream);
    return recording ? recording->PassSummary() : "";
}

}  // namespace dynobs::cli
