#pragma once
/// Reads an MCAP file (mcap_format.hpp) without reading it whole: the footer and summary at
/// open (schemas, channels, statistics, chunk indexes), then chunk by chunk as the messages are
/// asked for, in log-time order. Without a summary (a writer that left it out) one linear scan
/// at open finds the chunks and channels; it alone finds messages outside chunks, which a
/// summary does not index (writers use chunks or none). Every CRC is checked (data section, summary, each
/// chunk), and no length or offset is trusted: each must lie within the file, its section, its
/// record or its chunk, and a chunk may not claim more than max_chunk_bytes uncompressed.
/// Every problem is an InputError "FILE: RECORD at byte N: what", e.g.
/// "x.mcap: chunk at byte 1234: CRC mismatch (the file is corrupt)".
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "dynobs_ros2/mcap_format.hpp"

namespace dynobs::ros2 {

struct McapReaderOptions {
    /// The largest chunk accepted, uncompressed [bytes]; the reader holds about one in memory.
    std::uint64_t max_chunk_bytes{std::uint64_t{512} << 20};
    /// The largest summary section accepted [bytes] (some 100 bytes per chunk and channel).
    std::uint64_t max_summary_bytes{std::uint64_t{256} << 20};
    /// Read the data section once at open to check its CRC (the chunks' own CRCs are always
    /// checked as they are read).
    bool check_data_crc{true};
};

/// One message; `channel` points into the reader's channels().
struct McapMessage {
    const mcap::Channel* channel{nullptr};
    std::uint32_t sequence{0};
    std::uint64_t log_time_ns{0}, publish_time_ns{0};
    std::string data;
};

class McapReader {
public:
    /// Opens `path` and reads its footer and summary (or scans it); InputError naming the file
    /// when it cannot be read or is not a whole, valid MCAP file.
    explicit McapReader(const std::string& path, McapReaderOptions options = {});
    /// The same, of bytes in memory; `name` stands for the file in messages.
    static McapReader FromBytes(const std::string& name, std::string bytes,
                                McapReaderOptions options = {});
    ~McapReader();
    McapReader(McapReader&&) noexcept;
    McapReader& operator=(McapReader&&) noexcept;

    const mcap::Header& header() const;
    const std::map<std::uint16_t, mcap::Schema>& schemas() const;
    const std::map<std::uint16_t, mcap::Channel>& channels() const;
    /// The summary's statistics record, if the file has one.
    const std::optional<mcap::Statistics>& statistics() const;
    /// True when the summary's chunk indexes located the chunks (false: a linear scan did).
    bool indexed() const;

    /// Starts the iteration over (again), of the messages on `topics` only (all when empty).
    void Select(const std::set<std::string>& topics = {});
    /// The next message in log-time order (ties in file order), nullopt after the last one.
    /// InputError for a corrupt chunk.
    std::optional<McapMessage> Next();

private:
    struct Impl;
    explicit McapReader(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace dynobs::ros2
