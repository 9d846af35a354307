// An MCAP recording (ros2/, McapReader): opened from memory, every message read in log-time
// order; then, without the data section's CRC (which few mutations get past), every message
// again and those of one topic. Chunks are capped at 1 MiB uncompressed (the default is
// 512 MiB; the seeds' are 1 kB) so that inputs claiming large chunks cost ASan's allocator
// milliseconds, not the 1 s timeout.
#include <string>

#include "dynobs_ros2/mcap_reader.hpp"
#include "fuzz_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return dynobs::fuzz::ParseText(data, size, [](const std::string& bytes) {
        dynobs::ros2::McapReaderOptions options;
        options.max_chunk_bytes = std::uint64_t{1} << 20;
        try {
            auto checked = dynobs::ros2::McapReader::FromBytes("fuzz.mcap", bytes, options);
            while (checked.Next()) {
            }
        } catch (const dynobs::InputError&) {
        }
        options.check_data_crc = false;
        auto reader = dynobs::ros2::McapReader::FromBytes("fuzz.mcap", bytes, options);
        while (reader.Next()) {
        }
        if (reader.channels().empty()) return;
        reader.Select({reader.channels().begin()->second.topic});
        while (reader.Next()) {
        }
    });
}
