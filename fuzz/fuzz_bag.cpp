// A ROS 1 bag (docs/ros.md, "Bags"): BagStream opens it and plays its first frames. librosbag
// reads files only, so the bytes go to a memfd, opened by its /proc/self/fd path (no disk).
#include <sys/mman.h>
#include <unistd.h>

#include <string>

#include "dynobs_ros/bag_stream.hpp"
#include "fuzz_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const int fd = memfd_create("fuzz_bag", 0);
    if (fd < 0 || ftruncate(fd, 0) != 0 || pwrite(fd, data, size, 0) != static_cast<ssize_t>(size))
        return 0;
    static const std::string path = "/proc/self/fd/" + std::to_string(fd);
    dynobs::ros1::BagOptions options;  // the topics of `dynobs sim --bag`, as the seed has
    options.people_topic = "/stereo/left/people";
    return dynobs::fuzz::ParseText(data, 0, [&](const std::string&) {
        dynobs::ros1::BagStream stream(path, options);
        for (int i = 0; i < 3 && stream.Next(); ++i) {
        }
    });
}
