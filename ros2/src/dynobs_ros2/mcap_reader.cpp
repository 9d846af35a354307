#include "dynobs_ros2/mcap_reader.hpp"

#include <algorithm>
#include <tuple>
#include <utility>
#include <vector>

#include "dynobs/io/errors.hpp"
#include "dynobs_ros2/mcap_compression.hpp"
#include "dynobs_ros2/mcap_source.hpp"

namespace dynobs::ros2 {

using mcap::Opcode;

namespace {

constexpr std::uint64_t kHeaderAt = mcap::kMagic.size();
/// Magic, a header of two empty strings, a footer, magic.
constexpr std::uint64_t kMinFileBytes =
    2 * mcap::kMagic.size() + mcap::kRecordPrefixBytes + 8 + mcap::kFooterRecordBytes;
constexpr std::uint64_t kCrcBlockBytes = 1 << 20;
/// Messages outside chunks are read in runs of about this many bytes.
constexpr std::uint64_t kLooseRunBytes = 8 << 20;
/// A compressed chunk may be a little larger than its records (incompressible data).
constexpr std::uint64_t kCompressionSlackBytes = 1 << 16;
constexpr const char* kCorrupt = "CRC mismatch (the file is corrupt)";

std::uint8_t Op(Opcode op) { return static_cast<std::uint8_t>(op); }

/// A record's place: its opcode, its first byte and its content's.
struct RecordAt {
    std::uint8_t op{0};
    std::uint64_t at{0}, content_at{0}, length{0};
    std::uint64_t end() const { return content_at + length; }
};

/// The opcode and length of the record at `at` in `prefix` (its 9 first bytes).
RecordAt Prefix(std::string_view prefix, std::uint64_t at) {
    RecordAt r;
    r.op = static_cast<std::uint8_t>(prefix[0]);
    for (int i = 0; i < 8; ++i)
        r.length |= std::uint64_t{static_cast<unsigned char>(prefix[1 + i])} << (8 * i);
    r.at = at;
    r.content_at = at + mcap::kRecordPrefixBytes;
    return r;
}

std::string Where(std::uint8_t op, std::uint64_t at) {
    return mcap::OpcodeName(op) + " at byte " + std::to_string(at);
}

/// Chunks and runs of messages outside chunks, read one at a time.
struct Block {
    std::uint64_t start_time{0}, end_time{0};
    std::uint64_t at{0}, end{0};  ///< the chunk record, or the run of records
    bool chunk{true};
    std::optional<mcap::ChunkIndex> index;  ///< the summary's, to be matched
};

/// A loaded message waiting for its turn; ordered by log time, then file position.
struct Pending {
    std::uint64_t log_time{0}, block_at{0}, record_at{0};
    McapMessage message;
    bool operator>(const Pending& o) const {
        return std::tie(log_time, block_at, record_at) >
               std::tie(o.log_time, o.block_at, o.record_at);
    }
};

bool Same(const mcap::Schema& a, const mcap::Schema& b) {
    return a.name == b.name && a.encoding == b.encoding && a.data == b.data;
}
bool Same(const mcap::Channel& a, const mcap::Channel& b) {
    return a.schema_id == b.schema_id && a.topic == b.topic &&
           a.message_encoding == b.message_encoding && a.metadata == b.metadata;
}

}  // namespace

struct McapReader::Impl {
    std::string name;
    McapSource source;
    McapReaderOptions options;
    mcap::Header header;
    std::map<std::uint16_t, mcap::Schema> schemas;
    std::map<std::uint16_t, mcap::Channel> channels;
    std::optional<mcap::Statistics> statistics;
    bool indexed{false};
    std::uint64_t data_start{0}, data_end{0};  ///< after the header; the data end record
    std::vector<mcap::ChunkIndex> chunk_indexes;
    std::vector<Block> blocks;  ///< by start time
    mcap::Decompressor decompressor;
    // The iteration.
    std::set<std::string> topics;
    size_t next_block{0};
    std::vector<Pending> heap;

    Impl(std::string n, McapSource s, McapReaderOptions o)
        : name(std::move(n)), source(std::move(s)), options(o) {}

    [[noreturn]] void Fail(const std::string& where, const std::string& what) const {
        throw InputError(name + ": " + where + ": " + what);
    }
    std::string Read(std::uint64_t at, std::uint64_t n) const { return source.Read(at, n, name); }

    /// The record at `at`, which must lie within [at, end) ("the end of `section`").
    RecordAt RecordIn(std::uint64_t at, std::uint64_t end, const char* section) const {
        if (end < at || end - at < mcap::kRecordPrefixBytes)
            Fail("byte " + std::to_string(at), std::string("no room for a record before the end "
                                                           "of ") + section);
        const RecordAt r = Prefix(Read(at, mcap::kRecordPrefixBytes), at);
        if (r.length > end - r.content_at)
            Fail(Where(r.op, at), "its " + std::to_string(r.length) +
                                      " bytes run past the end of " + section + " (byte " +
                                      std::to_string(end) + ")");
        return r;
    }
    /// A record's content, at most `limit` bytes.
    std::string Content(const RecordAt& r, std::uint64_t limit) const {
        if (r.length > limit)
            Fail(Where(r.op, r.at), "a record of " + std::to_string(r.length) +
                                        " bytes, more than the " + std::to_string(limit) +
                                        " accepted");
        return Read(r.content_at, r.length);
    }
    template <typename Record>
    Record ParseAs(std::string_view content, const std::string& where) const {
        try {
            return mcap::Parse<Record>(content);
        } catch (const mcap::FormatError& e) {
            Fail(where, e.what());
        }
    }
    std::uint32_t CrcOf(std::uint64_t begin, std::uint64_t end) const {
        std::uint32_t crc = 0;
        for (std::uint64_t at = begin; at < end; at += kCrcBlockBytes)
            crc = mcap::Crc32(Read(at, std::min(kCrcBlockBytes, end - at)), crc);
        return crc;
    }

    void AddSchema(mcap::Schema schema, const std::string& where);
    void AddChannel(mcap::Channel channel, const std::string& where);
    void Open();
    mcap::Footer ReadFooter(std::uint64_t footer_at);
    void ReadSummary(const mcap::Footer& footer, std::uint64_t footer_at);
    void IndexedBlocks();
    void Scan();
    /// A block's messages on the selected topics (all with `keep` false: none), sorted.
    struct Loaded {
        std::vector<Pending> messages;
        std::uint64_t start_time{0}, end_time{0};
    };
    Loaded LoadChunk(const Block& block, bool keep);
    /// A chunk record's fields (its `records` dropped), its records uncompressed, its name.
    struct OpenedChunk {
        mcap::Chunk chunk;
        std::string records, where;
    };
    OpenedChunk OpenChunk(const Block& block);
    Loaded LoadRun(const Block& block);
    bool Skip(const Block& block) const;
    bool Selected(const mcap::Channel& channel) const {
        return topics.empty() || topics.count(channel.topic) > 0;
    }
};

void McapReader::Impl::AddSchema(mcap::Schema schema, const std::string& where) {
    if (schema.id == 0) return;  // invalid, and to be ignored (the specification)
    const auto [it, added] = schemas.emplace(schema.id, schema);
    if (!added && !Same(it->second, schema))
        Fail(where, "schema " + std::to_string(schema.id) + " defined twice, differently");
}

void McapReader::Impl::AddChannel(mcap::Channel channel, const std::string& where) {
    const auto [it, added] = channels.emplace(channel.id, channel);
    if (!added && !Same(it->second, channel))
        Fail(where, "channel " + std::to_string(channel.id) + " defined twice, differently");
}

void McapReader::Impl::Open() {
    const std::uint64_t size = source.size();
    const std::string head = Read(0, std::min<std::uint64_t>(size, mcap::kMagic.size()));
    if (head != mcap::kMagic.substr(0, head.size()))
        throw InputError(name + ": not an MCAP file (it does not start with the MCAP magic)");
    if (size < kMinFileBytes)
        throw InputError(name + ": truncated (" + std::to_string(size) +
                         " bytes, less than the smallest MCAP file)");
    if (Read(size - mcap::kMagic.size(), mcap::kMagic.size()) != mcap::kMagic)
        throw InputError(name + ": truncated: it does not end with the MCAP magic, so it has no "
                                "footer (a recording cut short, or that did not end cleanly)");
    const std::uint64_t footer_at = size - mcap::kMagic.size() - mcap::kFooterRecordBytes;
    const RecordAt h = RecordIn(kHeaderAt, footer_at, "the file");
    if (h.op != Op(Opcode::kHeader))
        Fail(Where(h.op, h.at), "expected the header record after the magic");
    header = ParseAs<mcap::Header>(Content(h, options.max_summary_bytes), Where(h.op, h.at));
    data_start = h.end();
    const mcap::Footer footer = ReadFooter(footer_at);
    ReadSummary(footer, footer_at);
    const RecordAt e = RecordIn(data_end, footer_at, "the file");
    if (e.op != Op(Opcode::kDataEnd) || e.length != 4)
        Fail(Where(e.op, e.at), "expected the data end record (13 bytes) before the summary");
    const auto data_crc = ParseAs<mcap::DataEnd>(Read(e.content_at, 4), Where(e.op, e.at));
    if (options.check_data_crc && data_crc.data_section_crc != 0 &&
        CrcOf(0, data_end) != data_crc.data_section_crc)
        Fail(Where(e.op, e.at), std::string("the data section's ") + kCorrupt);
    indexed = !chunk_indexes.empty() ||
              (footer.summary_start != 0 && statistics && statistics->message_count == 0);
    if (indexed)
        IndexedBlocks();
    else
        Scan();
    std::stable_sort(blocks.begin(), blocks.end(), [](const Block& a, const Block& b) {
        return std::tie(a.start_time, a.at) < std::tie(b.start_time, b.at);
    });
}

mcap::Footer McapReader::Impl::ReadFooter(std::uint64_t footer_at) {
    const RecordAt f = RecordIn(footer_at, footer_at + mcap::kFooterRecordBytes, "the file");
    if (f.op != Op(Opcode::kFooter) || f.length != 20)
        Fail(Where(f.op, f.at), "expected the footer record (29 bytes) before the final magic");
    const auto footer = ParseAs<mcap::Footer>(Read(f.content_at, 20), Where(f.op, f.at));
    const std::uint64_t first = data_start + mcap::kDataEndRecordBytes;
    const auto bad = [&](std::uint64_t offset) {
        return offset != 0 && (offset < first || offset > footer_at);
    };
    if (bad(footer.summary_start) || bad(footer.summary_offset_start) ||
        (footer.summary_start != 0 && footer.summary_offset_start != 0 &&
         footer.summary_offset_start < footer.summary_start))
        Fail(Where(f.op, f.at), "a summary offset outside the file (summary_start " +
                                    std::to_string(footer.summary_start) +
                                    ", summary_offset_start " +
                                    std::to_string(footer.summary_offset_start) + ")");
    const std::uint64_t summary_end =
        footer.summary_offset_start ? footer.summary_offset_start : footer_at;
    data_end = (footer.summary_start ? footer.summary_start : summary_end) -
               mcap::kDataEndRecordBytes;
    if (data_end < data_start) Fail(Where(f.op, f.at), "no room for the data end record");
    const std::uint64_t crc_from = footer.summary_start ? footer.summary_start : summary_end;
    if (footer.summary_crc != 0 &&
        CrcOf(crc_from, footer_at + mcap::kFooterRecordBytes - 4) != footer.summary_crc)
        Fail(Where(f.op, f.at), std::string("the summary's ") + kCorrupt);
    return footer;
}

void McapReader::Impl::ReadSummary(const mcap::Footer& footer, std::uint64_t footer_at) {
    const std::uint64_t summary_end =
        footer.summary_offset_start ? footer.summary_offset_start : footer_at;
    if (footer.summary_start != 0) {
        if (summary_end - footer.summary_start > options.max_summary_bytes)
            Fail("summary at byte " + std::to_string(footer.summary_start),
                 "a summary of " + std::to_string(summary_end - footer.summary_start) +
                     " bytes, more than the " + std::to_string(options.max_summary_bytes) +
                     " accepted");
        for (std::uint64_t at = footer.summary_start; at < summary_end;) {
            const RecordAt r = RecordIn(at, summary_end, "the summary");
            const std::string where = Where(r.op, r.at);
            if (r.op == Op(Opcode::kSchema))
                AddSchema(ParseAs<mcap::Schema>(Content(r, r.length), where), where);
            else if (r.op == Op(Opcode::kChannel))
                AddChannel(ParseAs<mcap::Channel>(Content(r, r.length), where), where);
            else if (r.op == Op(Opcode::kChunkIndex))
                chunk_indexes.push_back(ParseAs<mcap::ChunkIndex>(Content(r, r.length), where));
            else if (r.op == Op(Opcode::kStatistics))
                statistics = ParseAs<mcap::Statistics>(Content(r, r.length), where);
            at = r.end();
        }
    }
    for (std::uint64_t at = footer.summary_offset_start; at != 0 && at < footer_at;) {
        const RecordAt r = RecordIn(at, footer_at, "the summary offsets");
        if (r.op != Op(Opcode::kSummaryOffset))
            Fail(Where(r.op, r.at), "expected a summary offset record");
        const auto group = ParseAs<mcap::SummaryOffset>(Content(r, r.length), Where(r.op, r.at));
        if (footer.summary_start == 0 || group.group_start < footer.summary_start ||
            group.group_start > summary_end || group.group_length > summary_end - group.group_start)
            Fail(Where(r.op, r.at), "a group outside the summary");
        at = r.end();
    }
}

void McapReader::Impl::IndexedBlocks() {
    for (const mcap::ChunkIndex& index : chunk_indexes) {
        const std::string where = "chunk index of the chunk at byte " +
                                  std::to_string(index.chunk_start_offset);
        const std::uint64_t at = index.chunk_start_offset;
        if (at < data_start || at > data_end || index.chunk_length > data_end - at ||
            index.chunk_length < mcap::kRecordPrefixBytes)
            Fail(where, "the chunk lies outside the data section");
        const std::uint64_t indexes_at = at + index.chunk_length;
        if (index.message_index_length > data_end - indexes_at)
            Fail(where, "its message indexes lie outside the data section");
        for (const auto& [channel, offset] : index.message_index_offsets)
            if (offset < indexes_at || offset >= indexes_at + index.message_index_length)
                Fail(where, "the message index of channel " + std::to_string(channel) +
                                " lies outside the chunk's message indexes");
        if (index.message_start_time > index.message_end_time)
            Fail(where, "its messages end before they start");
        blocks.push_back({index.message_start_time, index.message_end_time, at,
                          at + index.chunk_length, true, index});
    }
}

/// No summary to seek with: one pass over the data section finds the schemas and channels,
/// the chunks (each read, so that the channels in them are known) and runs of loose messages.
void McapReader::Impl::Scan() {
    Block run{0, 0, 0, 0, false, std::nullopt};  // messages outside chunks, since run.at
    bool in_run = false;
    const auto end_run = [&] {
        if (in_run) blocks.push_back(run);
        in_run = false;
    };
    for (std::uint64_t at = data_start; at < data_end;) {
        const RecordAt r = RecordIn(at, data_end, "the data section");
        const std::string where = Where(r.op, r.at);
        const std::uint64_t limit = options.max_chunk_bytes + kCompressionSlackBytes;
        if (r.op == Op(Opcode::kSchema)) {
            AddSchema(ParseAs<mcap::Schema>(Content(r, limit), where), where);
        } else if (r.op == Op(Opcode::kChannel)) {
            AddChannel(ParseAs<mcap::Channel>(Content(r, limit), where), where);
        } else if (r.op == Op(Opcode::kMessage)) {
            const auto m = ParseAs<mcap::Message>(Content(r, limit), where);
            if (channels.count(m.channel_id) == 0)
                Fail(where, "a message on channel " + std::to_string(m.channel_id) +
                                ", which no channel record before it defines");
            if (!in_run) run = Block{m.log_time, m.log_time, r.at, r.end(), false, std::nullopt};
            in_run = true;
            run.start_time = std::min(run.start_time, m.log_time);
            run.end_time = std::max(run.end_time, m.log_time);
            run.end = r.end();
            if (run.end - run.at >= kLooseRunBytes) end_run();
        } else if (r.op == Op(Opcode::kChunk)) {
            end_run();
            Block chunk{0, 0, r.at, r.end(), true, std::nullopt};
            const Loaded loaded = LoadChunk(chunk, false);  // checks it, learns its channels
            chunk.start_time = loaded.start_time;
            chunk.end_time = loaded.end_time;
            blocks.push_back(chunk);
        } else if (r.op == Op(Opcode::kHeader) || r.op == Op(Opcode::kFooter) ||
                   r.op == Op(Opcode::kDataEnd)) {
            Fail(where, "a " + mcap::OpcodeName(r.op) + " record inside the data section");
        }
        at = r.end();
    }
    end_run();
}

/// The chunk record of `block`, checked against its index, its records uncompressed and their
/// CRC checked.
McapReader::Impl::OpenedChunk McapReader::Impl::OpenChunk(const Block& block) {
    const RecordAt r = RecordIn(block.at, data_end, "the data section");
    const std::string where = Where(r.op, r.at);
    if (r.op != Op(Opcode::kChunk)) Fail(where, "expected a chunk record (its chunk index says)");
    if (block.index && r.end() - r.at != block.index->chunk_length)
        Fail(where, "its length does not match its chunk index");
    mcap::Chunk chunk = ParseAs<mcap::Chunk>(
        Content(r, options.max_chunk_bytes + kCompressionSlackBytes), where);
    if (chunk.uncompressed_size > options.max_chunk_bytes)
        Fail(where, std::to_string(chunk.uncompressed_size) + " bytes uncompressed, more than "
                    "the " + std::to_string(options.max_chunk_bytes) + " accepted");
    const mcap::ChunkIndex* index = block.index ? &*block.index : nullptr;
    if (index && (index->message_start_time != chunk.message_start_time ||
                  index->message_end_time != chunk.message_end_time ||
                  index->compression != chunk.compression ||
                  index->compressed_size != chunk.records.size() ||
                  index->uncompressed_size != chunk.uncompressed_size))
        Fail(where, "it does not match its chunk index in the summary");
    if (!mcap::KnownCompression(chunk.compression))
        Fail(where, "unknown compression '" + chunk.compression + "'");
    std::string records;
    try {
        records = decompressor.Decompress(chunk.compression, chunk.records,
                                          chunk.uncompressed_size);
    } catch (const mcap::FormatError& e) {
        Fail(where, e.what());
    }
    chunk.records.clear();
    chunk.records.shrink_to_fit();
    if (chunk.uncompressed_crc != 0 && mcap::Crc32(records) != chunk.uncompressed_crc)
        Fail(where, kCorrupt);
    return {std::move(chunk), std::move(records), where};
}

/// The records of a chunk: its schemas and channels learnt, its messages checked (and kept).
McapReader::Impl::Loaded McapReader::Impl::LoadChunk(const Block& block, bool keep) {
    const OpenedChunk opened = OpenChunk(block);
    const mcap::Chunk& chunk = opened.chunk;
    const std::string& where = opened.where;
    const std::string& records = opened.records;
    Loaded loaded{{}, chunk.message_start_time, chunk.message_end_time};
    const std::string_view view(records);
    for (std::uint64_t at = 0; at < view.size();) {
        if (view.size() - at < mcap::kRecordPrefixBytes)
            Fail(where, "a record cut short at byte " + std::to_string(at) + " of its records");
        const RecordAt inner = Prefix(view.substr(at, mcap::kRecordPrefixBytes), at);
        const std::string inner_where = Where(inner.op, at) + " of the " + where;
        if (inner.length > view.size() - inner.content_at)
            Fail(inner_where, "its " + std::to_string(inner.length) +
                                  " bytes run past the end of its chunk");
        const std::string_view content = view.substr(inner.content_at, inner.length);
        if (inner.op == Op(Opcode::kSchema)) {
            AddSchema(ParseAs<mcap::Schema>(content, inner_where), inner_where);
        } else if (inner.op == Op(Opcode::kChannel)) {
            AddChannel(ParseAs<mcap::Channel>(content, inner_where), inner_where);
        } else if (inner.op == Op(Opcode::kMessage)) {
            auto m = ParseAs<mcap::Message>(content, inner_where);
            const auto channel = channels.find(m.channel_id);
            if (channel == channels.end())
                Fail(inner_where, "a message on channel " + std::to_string(m.channel_id) +
                                      ", which no channel record before it defines");
            if (m.log_time < chunk.message_start_time || m.log_time > chunk.message_end_time)
                Fail(inner_where, "log time " + std::to_string(m.log_time) +
                                      " outside its chunk's [" +
                                      std::to_string(chunk.message_start_time) + ", " +
                                      std::to_string(chunk.message_end_time) + "]");
            if (keep && Selected(channel->second))
                loaded.messages.push_back({m.log_time, block.at, at,
                                           {&channel->second, m.sequence, m.log_time,
                                            m.publish_time, std::move(m.data)}});
        }
        at = inner.end();
    }
    return loaded;
}

McapReader::Impl::Loaded McapReader::Impl::LoadRun(const Block& block) {
    Loaded loaded{{}, block.start_time, block.end_time};
    for (std::uint64_t at = block.at; at < block.end;) {
        const RecordAt r = RecordIn(at, block.end, "the data section");
        if (r.op == Op(Opcode::kMessage)) {
            const std::string where = Where(r.op, r.at);
            auto m = ParseAs<mcap::Message>(
                Content(r, options.max_chunk_bytes + kCompressionSlackBytes), where);
            const auto channel = channels.find(m.channel_id);
            if (channel == channels.end())
                Fail(where, "a message on unknown channel " + std::to_string(m.channel_id));
            if (Selected(channel->second))
                loaded.messages.push_back({m.log_time, block.at, r.at,
                                           {&channel->second, m.sequence, m.log_time,
                                            m.publish_time, std::move(m.data)}});
        }
        at = r.end();
    }
    return loaded;
}

/// True when the block's chunk index shows no channel on the selected topics.
bool McapReader::Impl::Skip(const Block& block) const {
    if (topics.empty() || !block.index || block.index->message_index_offsets.empty())
        return false;
    for (const auto& [id, offset] : block.index->message_index_offsets) {
        const auto channel = channels.find(id);
        if (channel == channels.end() || Selected(channel->second)) return false;
    }
    return true;
}

McapReader::McapReader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) { impl_->Open(); }

McapReader::McapReader(const std::string& path, McapReaderOptions options)
    : McapReader(std::make_unique<Impl>(path, McapSource::File(path), options)) {}

McapReader McapReader::FromBytes(const std::string& name, std::string bytes,
                                 McapReaderOptions options) {
    return McapReader(std::make_unique<Impl>(name, McapSource::Memory(std::move(bytes)), options));
}

McapReader::~McapReader() = default;
McapReader::McapReader(McapReader&&) noexcept = default;
McapReader& McapReader::operator=(McapReader&&) noexcept = default;

const mcap::Header& McapReader::header() const { return impl_->header; }
const std::map<std::uint16_t, mcap::Schema>& McapReader::schemas() const {
    return impl_->schemas;
}
const std::map<std::uint16_t, mcap::Channel>& McapReader::channels() const {
    return impl_->channels;
}
const std::optional<mcap::Statistics>& McapReader::statistics() const {
    return impl_->statistics;
}
bool McapReader::indexed() const { return impl_->indexed; }

void McapReader::Select(const std::set<std::string>& topics) {
    impl_->topics = topics;
    impl_->next_block = 0;
    impl_->heap.clear();
}

std::optional<McapMessage> McapReader::Next() {
    Impl& s = *impl_;
    const auto later = [](const Pending& a, const Pending& b) { return a > b; };
    // Every block that starts before the earliest waiting message may hold earlier ones.
    while (s.next_block < s.blocks.size() &&
           (s.heap.empty() || s.blocks[s.next_block].start_time <= s.heap.front().log_time)) {
        const Block& block = s.blocks[s.next_block++];
        if (s.Skip(block)) continue;
        Impl::Loaded loaded = block.chunk ? s.LoadChunk(block, true) : s.LoadRun(block);
        for (Pending& p : loaded.messages) {
            s.heap.push_back(std::move(p));
            std::push_heap(s.heap.begin(), s.heap.end(), later);
        }
    }
    if (s.heap.empty()) return std::nullopt;
    std::pop_heap(s.heap.begin(), s.heap.end(), later);
    McapMessage message = std::move(s.heap.back().message);
    s.heap.pop_back();
    return message;
}

}  // namespace dynobs::ros2
