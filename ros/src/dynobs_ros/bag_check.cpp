#include "dynobs_ros/bag_check.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "dynobs/io/errors.hpp"

namespace dynobs::ros1 {
namespace {

// Record op codes and sizes of the format.
constexpr std::uint8_t kMessage = 0x02, kBagHeader = 0x03, kIndex = 0x04, kChunk = 0x05,
                       kChunkInfo = 0x06, kConnection = 0x07;
constexpr std::uint64_t kVersionLineBytes = 13;  // "#ROSBAG V2.0\n"
constexpr std::uint64_t kIndexEntryBytes = 12;   // time (8) + offset (4)
constexpr std::uint64_t kChunkCountBytes = 8;    // connection (4) + count (4)
/// cpp_common's header parser refuses longer fields; a larger uncompressed chunk is not a
/// recording either (rosbag's chunks are 768 KiB, a single 4K colour image 25 MiB).
constexpr std::uint32_t kMaxField = 1000000;
constexpr std::uint64_t kMaxChunkBytes = std::uint64_t{512} << 20;
/// Record headers are a few fields; a connection's (its message definition) some kB.
constexpr std::uint32_t kMaxHeader = 1 << 20;
constexpr std::uint64_t kMaxConnectionHeader = 16 << 20;
constexpr std::uint64_t kMaxLz4Ratio = 255;  // LZ4's largest compression ratio

/// A record: where it starts, its header's fields, where its data lies.
struct Record {
    std::uint64_t at{0}, data_at{0}, data_len{0};
    std::map<std::string, std::string> fields;
    std::uint8_t op() const { return Get<std::uint8_t>("op"); }
    template <typename T>
    T Get(const std::string& name) const;
};

class Checker {
public:
    Checker(const std::string& path, std::ifstream& in, std::uint64_t size)
        : path_(path), in_(in), size_(size) {}

    [[noreturn]] void Fail(std::uint64_t at, const std::string& what) const {
        throw InputError(path_ + ": a truncated or corrupt bag (at byte " + std::to_string(at) +
                         " of " + std::to_string(size_) + ": " + what + ")");
    }

    /// The record at `at` within [at, end), its header fields parsed.
    Record Read(std::uint64_t at, std::uint64_t end) {
        Record r;
        r.at = at;
        const std::uint32_t header_len = U32(at, end, "header length");
        const std::uint64_t header_at = at + 4;
        if (header_len > kMaxHeader)
            Fail(at, "a header of " + std::to_string(header_len) + " bytes");
        if (header_len > end - header_at)
            Fail(at, "a header of " + std::to_string(header_len) + " bytes runs past " +
                         (end == size_ ? "the end of the file" : "its chunk"));
        r.fields = Fields(Bytes(header_at, header_len), header_at);
        r.data_at = header_at + header_len;
        r.data_len = U32(r.data_at, end, "data length");
        r.data_at += 4;
        if (r.data_len > end - r.data_at)
            Fail(at, "data of " + std::to_string(r.data_len) + " bytes runs past " +
                         (end == size_ ? "the end of the file" : "its chunk"));
        if (r.fields.count("op") == 0 || r.fields.at("op").size() != 1) Fail(at, "no 'op' field");
        return r;
    }

    /// The header fields "name=value", each length within the header.
    std::map<std::string, std::string> Fields(const std::string& header, std::uint64_t at) const {
        std::map<std::string, std::string> fields;
        for (size_t i = 0; i < header.size();) {
            if (header.size() - i < 4) Fail(at + i, "a header field without its length");
            std::uint32_t len = 0;
            std::memcpy(&len, header.data() + i, 4);
            i += 4;
            if (len > header.size() - i || len > kMaxField)
                Fail(at + i, "a header field of " + std::to_string(len) + " bytes");
            const std::string field = header.substr(i, len);
            i += len;
            const size_t equals = field.find('=');
            if (equals == std::string::npos) Fail(at + i, "a header field without '='");
            fields[field.substr(0, equals)] = field.substr(equals + 1);
        }
        return fields;
    }

    std::string Bytes(std::uint64_t at, std::uint64_t n) {
        std::string bytes(n, '\0');
        in_.clear();
        in_.seekg(static_cast<std::streamoff>(at));
        in_.read(bytes.data(), static_cast<std::streamsize>(n));
        if (static_cast<std::uint64_t>(in_.gcount()) != n) Fail(at, "cannot be read");
        return bytes;
    }

    std::uint32_t U32(std::uint64_t at, std::uint64_t end, const char* what) {
        if (end < at || end - at < 4) Fail(at, std::string("no room for the ") + what);
        std::uint32_t v = 0;
        std::memcpy(&v, Bytes(at, 4).data(), 4);
        return v;
    }

    void CheckIndex(const Record& bag_header);

    /// A connection record's data: a header of its own (topic, type, md5sum, definition).
    void ConnectionHeader(const Record& r) {
        if (r.data_len > kMaxConnectionHeader)
            Fail(r.at, "a connection header of " + std::to_string(r.data_len) + " bytes");
        Fields(Bytes(r.data_at, r.data_len), r.data_at);
    }

private:
    /// Connection ids of the index; chunk infos (position, connections in it).
    void CheckChunk(std::uint64_t chunk_pos, size_t connections_in_chunk);
    std::set<std::uint64_t> InnerRecords(const Record& chunk);

    std::string path_;
    std::ifstream& in_;
    std::uint64_t size_;
    std::set<std::uint32_t> connections_;
};

template <typename T>
T Record::Get(const std::string& name) const {
    const auto it = fields.find(name);
    T value{};
    if (it == fields.end() || it->second.size() != sizeof(T))
        throw InputError("field '" + name + "'");  // rethrown with the place by CheckBagStructure
    std::memcpy(&value, it->second.data(), sizeof(T));
    return value;
}

void Checker::CheckIndex(const Record& bag_header) {
    const auto index_pos = bag_header.Get<std::uint64_t>("index_pos");
    const auto conn_count = bag_header.Get<std::uint32_t>("conn_count");
    const auto chunk_count = bag_header.Get<std::uint32_t>("chunk_count");
    if (index_pos == 0) return;  // unindexed: rosbag::Bag::open says so
    if (index_pos < kVersionLineBytes || index_pos >= size_)
        Fail(bag_header.at,
             "the index at byte " + std::to_string(index_pos) + " is past the end of the file");
    std::uint64_t at = index_pos;
    for (std::uint32_t i = 0; i < conn_count; ++i) {
        const Record r = Read(at, size_);
        if (r.op() != kConnection) Fail(at, "expected a connection record");
        connections_.insert(r.Get<std::uint32_t>("conn"));
        ConnectionHeader(r);
        at = r.data_at + r.data_len;
    }
    std::vector<std::pair<std::uint64_t, size_t>> chunks;
    for (std::uint32_t i = 0; i < chunk_count; ++i) {
        const Record r = Read(at, size_);
        if (r.op() != kChunkInfo) Fail(at, "expected a chunk info record");
        const auto count = r.Get<std::uint32_t>("count");
        if (r.data_len != kChunkCountBytes * count) Fail(at, "a chunk info of the wrong size");
        chunks.emplace_back(r.Get<std::uint64_t>("chunk_pos"), count);
        at = r.data_at + r.data_len;
    }
    for (const auto& [chunk_pos, count] : chunks) CheckChunk(chunk_pos, count);
}

void Checker::CheckChunk(std::uint64_t chunk_pos, size_t connections_in_chunk) {
    if (chunk_pos < kVersionLineBytes || chunk_pos >= size_)
        Fail(chunk_pos, "a chunk past the end of the file");
    const Record chunk = Read(chunk_pos, size_);
    if (chunk.op() != kChunk) Fail(chunk_pos, "expected a chunk record");
    const std::string& compression =
        chunk.fields.count("compression") ? chunk.fields.at("compression") : std::string();
    const auto size = chunk.Get<std::uint32_t>("size");
    std::set<std::uint64_t> starts;  // offsets of the records in an uncompressed chunk
    if (compression == "none") {
        if (size != chunk.data_len) Fail(chunk_pos, "an uncompressed chunk of two sizes");
        starts = InnerRecords(chunk);
    } else if (compression == "lz4" || compression == "bz2") {
        const std::uint64_t most =
            compression == "lz4" ? kMaxLz4Ratio * chunk.data_len + 64 : kMaxChunkBytes;
        if (size > kMaxChunkBytes || size > most)
            Fail(chunk_pos, "a chunk of " + std::to_string(size) + " bytes uncompressed");
    } else {
        Fail(chunk_pos, "unknown compression '" + compression + "'");
    }
    std::uint64_t at = chunk.data_at + chunk.data_len;
    for (size_t c = 0; c < connections_in_chunk; ++c) {
        const Record index = Read(at, size_);
        if (index.op() != kIndex) Fail(at, "expected an index record after the chunk");
        const auto count = index.Get<std::uint32_t>("count");
        if (index.data_len != kIndexEntryBytes * count) Fail(at, "an index of the wrong size");
        if (connections_.count(index.Get<std::uint32_t>("conn")) == 0)
            Fail(at, "an index of an unknown connection");
        const std::string entries = Bytes(index.data_at, index.data_len);
        for (std::uint32_t e = 0; e < count; ++e) {
            std::uint32_t offset = 0;
            std::memcpy(&offset, entries.data() + kIndexEntryBytes * e + 8, 4);
            const bool inside = compression == "none" ? starts.count(offset) > 0
                                                      : std::uint64_t{offset} + 8 <= size;
            if (!inside) Fail(index.data_at, "an index entry outside its chunk");
        }
        at = index.data_at + index.data_len;
    }
}

/// The records inside an uncompressed chunk (connections and messages), each within the
/// chunk; their offsets from the chunk's data.
std::set<std::uint64_t> Checker::InnerRecords(const Record& chunk) {
    std::set<std::uint64_t> starts;
    const std::uint64_t end = chunk.data_at + chunk.data_len;
    for (std::uint64_t at = chunk.data_at; at < end;) {
        const Record r = Read(at, end);
        if (r.op() != kMessage && r.op() != kConnection)
            Fail(at, "a record of op " + std::to_string(r.op()) + " inside a chunk");
        if (r.op() == kConnection) ConnectionHeader(r);
        starts.insert(at - chunk.data_at);
        at = r.data_at + r.data_len;
    }
    return starts;
}

}  // namespace

void CheckBagStructure(const std::string& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw InputError(path + ": cannot be read");
    const auto size = static_cast<std::uint64_t>(in.tellg());
    Checker check(path, in, size);
    try {
        const Record header = check.Read(kVersionLineBytes, size);
        if (header.op() != kBagHeader) check.Fail(kVersionLineBytes, "expected the bag header");
        check.CheckIndex(header);
    } catch (const InputError& e) {
        const std::string what = e.what();
        if (what.rfind("field '", 0) == 0)  // Record::Get: a missing or mis-sized field
            throw InputError(path + ": a truncated or corrupt bag (a record without its " + what +
                             ")");
        throw;
    }
}

}  // namespace dynobs::ros1
