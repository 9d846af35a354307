#pragma once
/// Writes an MCAP file (mcap_format.hpp): the header, chunks of schema, channel and message
/// records (each chunk compressed, with the CRC-32 of its records and followed by its message
/// indexes), the data end record with the data section's CRC-32, and the summary (schemas,
/// channels, statistics, chunk indexes, then the summary offsets) that readers seek with; the
/// footer carries the summary's CRC-32. As every dynobs file, it is written to the hidden
/// PartialPath (io/writers.hpp) and renamed on Close: a process killed at any moment leaves no
/// half-written file under the final name.
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "dynobs_ros2/mcap_format.hpp"

namespace dynobs::ros2 {

enum class McapCompression { kNone, kLz4, kZstd };
/// The chunk's compression field: "", "lz4", "zstd".
std::string McapCompressionName(McapCompression compression);

struct McapWriterOptions {
    std::string profile{"ros2"};    ///< the header's profile (the MCAP ros2 profile: CDR, .msg)
    std::string library{"dynobs"};  ///< the header's library: who wrote the file
    /// A chunk is closed once its uncompressed records reach this size [bytes]; readers hold
    /// about one chunk in memory.
    std::uint64_t chunk_size_bytes{1 << 20};
    McapCompression compression{McapCompression::kZstd};
    /// Write the summary and its offsets (readers seek by it); without, readers scan the file.
    bool summary{true};
};
/// Empty string if valid, else a message naming the bad field.
std::string Validate(const McapWriterOptions& options);

class McapWriter {
public:
    /// Creates PartialPath(path) and writes the magic and header; InputError naming `path`
    /// when it cannot; std::invalid_argument for options that do not Validate.
    explicit McapWriter(std::string path, McapWriterOptions options = {});
    /// Without Close: removes the partial file (nothing under `path` is touched).
    ~McapWriter();
    McapWriter(const McapWriter&) = delete;
    McapWriter& operator=(const McapWriter&) = delete;

    /// A schema (ros2: name "pkg/msg/Type", encoding "ros2msg", data the .msg text); its id,
    /// 1, 2, ... std::length_error past 65535.
    std::uint16_t AddSchema(const std::string& name, const std::string& encoding,
                            const std::string& data);
    /// A channel (ros2: message_encoding "cdr", metadata offered_qos_profiles); schema_id 0
    /// for none, else one of AddSchema (std::invalid_argument otherwise). Its id, 1, 2, ...
    std::uint16_t AddChannel(const std::string& topic, const std::string& message_encoding,
                             std::uint16_t schema_id, const mcap::KeyValues& metadata = {});
    /// One message on a channel of AddChannel (std::invalid_argument otherwise); times in
    /// nanoseconds, in any order. InputError naming the file when it cannot be written.
    void Write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
               std::uint64_t publish_time_ns, const std::string& data);
    /// Writes the last chunk, the data end, the summary and the footer, and renames the
    /// partial file to `path`. InputError naming the file when it cannot; std::logic_error
    /// when called twice.
    void Close();
    const std::string& path() const { return path_; }

private:
    struct State;
    std::string path_;
    std::unique_ptr<State> state_;
};

}  // namespace dynobs::ros2
