#pragma once
/// The CLI's ROS 2 recordings (docs/ros2.md, "Reading a ROS 2 recording"): `dynobs run X.mcap`
/// and `dynobs run FOLDER` (a rosbag2 folder) with the options of a bag input (BagInputOptions)
/// and --odom-topic. mcap_input.cpp is compiled where dynobs is built with MCAP support
/// (DYNOBS_HAVE_MCAP); without it the inline functions below say so.
#include <filesystem>
#include <memory>
#include <string>

#include "args.hpp"
#include "dynobs/io/errors.hpp"
#include "dynobs/io/frame_stream.hpp"

namespace dynobs::cli {

#ifdef DYNOBS_HAVE_MCAP

/// True when `path` names a ROS 2 recording (ros2::IsMcapRecordingPath): a .mcap file or a
/// folder holding metadata.yaml.
bool IsMcapPath(const std::string& path);
/// The recording at `path` with the recording options of `args` (McapStream).
std::unique_ptr<FrameStream> OpenMcapStream(const std::string& path, const Args& args);
/// What a ROS 2 recording's pass left out (McapStream::PassSummary); empty for another stream.
std::string McapPassSummary(const FrameStream& stream);

#else  // no MCAP in this build: a .mcap file or a rosbag2 folder is refused, saying why

inline bool IsMcapPath(const std::string& path) {
    std::error_code ec;
    const std::filesystem::path p(path);
    return p.extension() == ".mcap" || std::filesystem::exists(p / "metadata.yaml", ec);
}
[[noreturn]] inline std::unique_ptr<FrameStream> OpenMcapStream(const std::string& path,
                                                                const Args&) {
    throw InputError(path + ": a ROS 2 recording, and this dynobs was built without MCAP support "
                            "(liblz4 or libzstd was not found when it was configured; "
                            "scripts/install-deps.sh installs them, then configure again)");
}
inline std::string McapPassSummary(const FrameStream&) { return ""; }

#endif

/// UsageError when `args` has an option that only a ROS 2 recording takes (--odom-topic) and
/// `path` is not one.
inline void RefuseMcapOptions(const Args& args, const std::string& path) {
    if (args.options.count("odom-topic"))
        throw UsageError("--odom-topic is an option of a ROS 2 recording (.mcap or a rosbag2 "
                         "folder), and " + path + " is not one");
}

}  // namespace dynobs::cli
