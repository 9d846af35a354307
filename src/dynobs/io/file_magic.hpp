#pragma once
/// Whether a file is of a format, told by its first bytes (a ROS 1 bag's "#ROSBAG V2.0", MCAP's
/// magic).
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace dynobs {

/// True when `path` is a regular file that starts with `magic`.
inline bool StartsWithMagic(const std::string& path, std::string_view magic) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return false;
    std::string head(magic.size(), '\0');
    std::ifstream in(path, std::ios::binary);
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    return in.gcount() == static_cast<std::streamsize>(head.size()) && head == magic;
}

}  // namespace dynobs
