#include "dynobs_ros2/mcap_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/writers.hpp"
#include "dynobs_ros2/mcap_compression.hpp"

namespace dynobs::ros2 {

using mcap::Opcode;

namespace {
constexpr std::uint64_t kMinChunkBytes = 1024;
constexpr std::uint64_t kMaxChunkBytes = std::uint64_t{256} << 20;  // readers cap at 512 MiB
constexpr std::uint64_t kFooterPrefixBytes = mcap::kFooterRecordBytes - 4;  // up to the CRC
}  // namespace

std::string McapCompressionName(McapCompression compression) {
    switch (compression) {
        case McapCompression::kLz4: return "lz4";
        case McapCompression::kZstd: return "zstd";
        case McapCompression::kNone: break;
    }
    return "";
}

std::string Validate(const McapWriterOptions& options) {
    if (options.chunk_size_bytes < kMinChunkBytes || options.chunk_size_bytes > kMaxChunkBytes)
        return "chunk_size_bytes: must be within [" + std::to_string(kMinChunkBytes) + ", " +
               std::to_string(kMaxChunkBytes) + "], got " +
               std::to_string(options.chunk_size_bytes);
    if (options.compression != McapCompression::kNone &&
        options.compression != McapCompression::kLz4 &&
        options.compression != McapCompression::kZstd)
        return "compression: must be none, lz4 or zstd";
    return "";
}

struct McapWriter::State {
    McapWriterOptions options;
    std::string partial;
    int fd{-1};
    bool closed{false};
    std::uint64_t offset{0};     ///< bytes written so far
    std::uint32_t data_crc{0};   ///< of every byte of the data section so far
    std::uint32_t summary_crc{0};
    bool in_summary{false};
    std::vector<mcap::Schema> schemas;
    std::vector<mcap::Channel> channels;
    // The open chunk: its records, their time range and each channel's message index.
    std::string records;
    std::uint64_t start_time{0}, end_time{0};
    bool has_messages{false};
    std::map<std::uint16_t, mcap::MessageIndex> indexes;
    std::vector<mcap::ChunkIndex> chunk_indexes;
    mcap::Statistics statistics;

    void Emit(const std::string& path, const std::string& bytes) {
        if (in_summary)
            summary_crc = mcap::Crc32(bytes, summary_crc);
        else
            data_crc = mcap::Crc32(bytes, data_crc);
        WriteAll(fd, path, bytes);
        offset += bytes.size();
    }
    void FlushChunk(const std::string& path);
    void WriteSummary(const std::string& path);
};

void McapWriter::State::FlushChunk(const std::string& path) {
    if (records.empty()) return;
    mcap::Chunk chunk;
    chunk.message_start_time = has_messages ? start_time : 0;
    chunk.message_end_time = has_messages ? end_time : 0;
    chunk.uncompressed_size = records.size();
    chunk.uncompressed_crc = mcap::Crc32(records);
    chunk.compression = McapCompressionName(options.compression);
    chunk.records = mcap::Compress(chunk.compression, records);
    mcap::ChunkIndex index;
    index.message_start_time = chunk.message_start_time;
    index.message_end_time = chunk.message_end_time;
    index.chunk_start_offset = offset;
    index.compression = chunk.compression;
    index.compressed_size = chunk.records.size();
    index.uncompressed_size = chunk.uncompressed_size;
    Emit(path, mcap::Serialize(chunk));
    index.chunk_length = offset - index.chunk_start_offset;
    for (const auto& [channel, message_index] : indexes) {
        index.message_index_offsets[channel] = offset;
        Emit(path, mcap::Serialize(message_index));
    }
    index.message_index_length = offset - index.chunk_start_offset - index.chunk_length;
    chunk_indexes.push_back(std::move(index));
    ++statistics.chunk_count;
    records.clear();
    indexes.clear();
    has_messages = false;
}

void McapWriter::State::WriteSummary(const std::string& path) {
    in_summary = true;
    mcap::Footer footer;
    if (options.summary) {
        footer.summary_start = offset;
        std::vector<mcap::SummaryOffset> groups;
        const auto group = [&](Opcode op, const auto& records) {
            if (records.empty()) return;
            groups.push_back({static_cast<std::uint8_t>(op), offset, 0});
            for (const auto& r : records) Emit(path, mcap::Serialize(r));
            groups.back().group_length = offset - groups.back().group_start;
        };
        group(Opcode::kSchema, schemas);
        group(Opcode::kChannel, channels);
        group(Opcode::kStatistics, std::vector<mcap::Statistics>{statistics});
        group(Opcode::kChunkIndex, chunk_indexes);
        footer.summary_offset_start = offset;
        for (const auto& g : groups) Emit(path, mcap::Serialize(g));
    }
    // The summary CRC runs from the summary's start (or the footer's, without a summary)
    // through the footer's summary_offset_start.
    std::string bytes = mcap::Serialize(footer);
    footer.summary_crc = mcap::Crc32(std::string_view(bytes).substr(0, kFooterPrefixBytes),
                                     summary_crc);
    bytes = mcap::Serialize(footer);
    Emit(path, bytes + std::string(mcap::kMagic));
}

McapWriter::McapWriter(std::string path, McapWriterOptions options)
    : path_(std::move(path)), state_(std::make_unique<State>()) {
    if (const std::string error = Validate(options); !error.empty())
        throw std::invalid_argument("McapWriterOptions: " + error);
    state_->options = std::move(options);
    state_->partial = PartialPath(path_);
    state_->fd = ::open(state_->partial.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (state_->fd < 0)
        throw InputError("cannot write '" + path_ + "': " + std::strerror(errno));
    state_->Emit(path_, std::string(mcap::kMagic) +
                            mcap::Serialize(mcap::Header{state_->options.profile,
                                                         state_->options.library}));
}

McapWriter::~McapWriter() {
    if (state_->fd >= 0) ::close(state_->fd);
    if (!state_->closed) ::unlink(state_->partial.c_str());
}

std::uint16_t McapWriter::AddSchema(const std::string& name, const std::string& encoding,
                                    const std::string& data) {
    if (state_->schemas.size() >= 65535) throw std::length_error("MCAP: more than 65535 schemas");
    const auto id = static_cast<std::uint16_t>(state_->schemas.size() + 1);
    state_->schemas.push_back({id, name, encoding, data});
    state_->records += mcap::Serialize(state_->schemas.back());
    ++state_->statistics.schema_count;
    return id;
}

std::uint16_t McapWriter::AddChannel(const std::string& topic, const std::string& message_encoding,
                                     std::uint16_t schema_id, const mcap::KeyValues& metadata) {
    if (schema_id > state_->schemas.size())
        throw std::invalid_argument("MCAP: channel '" + topic + "' of unknown schema " +
                                    std::to_string(schema_id));
    if (state_->channels.size() >= 65535) throw std::length_error("MCAP: more than 65535 channels");
    const auto id = static_cast<std::uint16_t>(state_->channels.size() + 1);
    state_->channels.push_back({id, schema_id, topic, message_encoding, metadata});
    state_->records += mcap::Serialize(state_->channels.back());
    ++state_->statistics.channel_count;
    return id;
}

void McapWriter::Write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                       std::uint64_t publish_time_ns, const std::string& data) {
    State& s = *state_;
    if (s.closed) throw std::logic_error("McapWriter::Write after Close");
    if (channel_id == 0 || channel_id > s.channels.size())
        throw std::invalid_argument("MCAP: a message on unknown channel " +
                                    std::to_string(channel_id));
    mcap::MessageIndex& index = s.indexes[channel_id];
    index.channel_id = channel_id;
    index.records.emplace_back(log_time_ns, s.records.size());
    s.records += mcap::Serialize(
        mcap::Message{channel_id, sequence, log_time_ns, publish_time_ns, data});
    s.start_time = s.has_messages ? std::min(s.start_time, log_time_ns) : log_time_ns;
    s.end_time = s.has_messages ? std::max(s.end_time, log_time_ns) : log_time_ns;
    s.has_messages = true;
    mcap::Statistics& stats = s.statistics;
    stats.message_start_time =
        stats.message_count ? std::min(stats.message_start_time, log_time_ns) : log_time_ns;
    stats.message_end_time = std::max(stats.message_end_time, log_time_ns);
    ++stats.message_count;
    ++stats.channel_message_counts[channel_id];
    if (s.records.size() >= s.options.chunk_size_bytes) s.FlushChunk(path_);
}

void McapWriter::Close() {
    State& s = *state_;
    if (s.closed) throw std::logic_error("McapWriter::Close twice");
    s.FlushChunk(path_);
    s.Emit(path_, mcap::Serialize(mcap::DataEnd{s.data_crc}));
    s.WriteSummary(path_);
    const int fd = s.fd;
    s.fd = -1;
    if (::close(fd) != 0 || std::rename(s.partial.c_str(), path_.c_str()) != 0)
        throw InputError("cannot write '" + path_ + "': " + std::strerror(errno));
    s.closed = true;
}

}  // namespace dynobs::ros2
