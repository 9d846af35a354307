#include "dynobs_ros2/mcap_format.hpp"

#include <array>

namespace dynobs::ros2::mcap {
namespace {

/// Appends little-endian integers and length-prefixed fields to a record's content.
class Fields {
public:
    template <typename U>
    Fields& Int(U value) {
        for (size_t i = 0; i < sizeof(U); ++i)
            bytes_.push_back(static_cast<char>((value >> (8 * i)) & 0xFFu));
        return *this;
    }
    /// A uint32 byte length, then the bytes (String, and Schema's data).
    Fields& String(std::string_view s) {
        Int(static_cast<std::uint32_t>(s.size()));
        bytes_.append(s);
        return *this;
    }
    Fields& Raw(std::string_view s) {
        bytes_.append(s);
        return *this;
    }
    Fields& Map(const KeyValues& map) {
        Fields entries;
        for (const auto& [key, value] : map) entries.String(key).String(value);
        return String(entries.bytes());
    }
    Fields& Map(const std::map<std::uint16_t, std::uint64_t>& map) {
        Fields entries;
        for (const auto& [key, value] : map) entries.Int(key).Int(value);
        return String(entries.bytes_);
    }
    const std::string& bytes() const { return bytes_; }
    /// The whole record: opcode, uint64 content length, content.
    std::string Record(Opcode op) const {
        Fields record;
        record.Int(static_cast<std::uint8_t>(op)).Int(static_cast<std::uint64_t>(bytes_.size()));
        return record.bytes_ + bytes_;
    }

private:
    std::string bytes_;
};

/// Reads the fields of a record's content in order; FormatError when one runs past its end.
class Cursor {
public:
    explicit Cursor(std::string_view content) : content_(content) {}
    template <typename U>
    U Int(const char* field) {
        Need(sizeof(U), field);
        U value = 0;
        for (size_t i = 0; i < sizeof(U); ++i)
            value |= static_cast<U>(static_cast<U>(static_cast<unsigned char>(content_[at_ + i]))
                                    << (8 * i));
        at_ += sizeof(U);
        return value;
    }
    std::string_view Bytes(std::uint64_t n, const char* field) {
        Need(n, field);
        const std::string_view bytes = content_.substr(at_, n);
        at_ += n;
        return bytes;
    }
    std::string String(const char* field) {
        return std::string(Bytes(Int<std::uint32_t>(field), field));
    }
    std::string Rest() { return std::string(Bytes(content_.size() - at_, "data")); }
    KeyValues StringMap(const char* field) {
        Cursor entries(Bytes(Int<std::uint32_t>(field), field));
        KeyValues map;
        while (!entries.Done()) {
            std::string key = entries.String(field);
            map[key] = entries.String(field);
        }
        return map;
    }
    std::map<std::uint16_t, std::uint64_t> IdMap(const char* field) {
        Cursor entries(Bytes(Int<std::uint32_t>(field), field));
        std::map<std::uint16_t, std::uint64_t> map;
        while (!entries.Done()) {
            const auto key = entries.Int<std::uint16_t>(field);
            map[key] = entries.Int<std::uint64_t>(field);
        }
        return map;
    }
    bool Done() const { return at_ == content_.size(); }

private:
    void Need(std::uint64_t n, const char* field) const {
        if (n > content_.size() - at_)
            throw FormatError("field '" + std::string(field) + "' (" + std::to_string(n) +
                              " bytes) runs past the record's end (" +
                              std::to_string(content_.size() - at_) + " bytes left)");
    }
    std::string_view content_;
    std::uint64_t at_{0};
};

std::array<std::uint32_t, 256> MakeCrcTable() {
    std::array<std::uint32_t, 256> table{};
    for (std::uint32_t i = 0; i < 256; ++i) {
        std::uint32_t c = i;
        for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        table[i] = c;
    }
    return table;
}

}  // namespace

std::string OpcodeName(std::uint8_t opcode) {
    static const char* const kNames[] = {
        "header",      "footer",           "schema",     "channel",  "message",
        "chunk",       "message index",    "chunk index", "attachment", "attachment index",
        "statistics",  "metadata",         "metadata index", "summary offset", "data end"};
    if (opcode >= 0x01 && opcode <= 0x0F) return kNames[opcode - 1];
    static const char kHex[] = "0123456789abcdef";
    return std::string("record 0x") + kHex[opcode >> 4] + kHex[opcode & 0xF];
}

std::uint32_t Crc32(std::string_view bytes, std::uint32_t crc) {
    static const std::array<std::uint32_t, 256> kTable = MakeCrcTable();
    crc = ~crc;
    for (const char b : bytes)
        crc = kTable[(crc ^ static_cast<unsigned char>(b)) & 0xFFu] ^ (crc >> 8);
    return ~crc;
}

std::string Serialize(const Header& r) {
    return Fields().String(r.profile).String(r.library).Record(Opcode::kHeader);
}
std::string Serialize(const Footer& r) {
    return Fields().Int(r.summary_start).Int(r.summary_offset_start).Int(r.summary_crc)
        .Record(Opcode::kFooter);
}
std::string Serialize(const Schema& r) {
    return Fields().Int(r.id).String(r.name).String(r.encoding).String(r.data)
        .Record(Opcode::kSchema);
}
std::string Serialize(const Channel& r) {
    return Fields().Int(r.id).Int(r.schema_id).String(r.topic).String(r.message_encoding)
        .Map(r.metadata).Record(Opcode::kChannel);
}
std::string Serialize(const Message& r) {
    return Fields().Int(r.channel_id).Int(r.sequence).Int(r.log_time).Int(r.publish_time)
        .Raw(r.data).Record(Opcode::kMessage);
}
std::string Serialize(const Chunk& r) {
    return Fields().Int(r.message_start_time).Int(r.message_end_time).Int(r.uncompressed_size)
        .Int(r.uncompressed_crc).String(r.compression)
        .Int(static_cast<std::uint64_t>(r.records.size())).Raw(r.records).Record(Opcode::kChunk);
}
std::string Serialize(const MessageIndex& r) {
    Fields entries;
    for (const auto& [time, offset] : r.records) entries.Int(time).Int(offset);
    return Fields().Int(r.channel_id).String(entries.bytes())
        .Record(Opcode::kMessageIndex);
}
std::string Serialize(const ChunkIndex& r) {
    return Fields().Int(r.message_start_time).Int(r.message_end_time).Int(r.chunk_start_offset)
        .Int(r.chunk_length).Map(r.message_index_offsets).Int(r.message_index_length)
        .String(r.compression).Int(r.compressed_size).Int(r.uncompressed_size)
        .Record(Opcode::kChunkIndex);
}
std::string Serialize(const Statistics& r) {
    return Fields().Int(r.message_count).Int(r.schema_count).Int(r.channel_count)
        .Int(r.attachment_count).Int(r.metadata_count).Int(r.chunk_count)
        .Int(r.message_start_time).Int(r.message_end_time).Map(r.channel_message_counts)
        .Record(Opcode::kStatistics);
}
std::string Serialize(const Metadata& r) {
    return Fields().String(r.name).Map(r.metadata).Record(Opcode::kMetadata);
}
std::string Serialize(const SummaryOffset& r) {
    return Fields().Int(r.group_opcode).Int(r.group_start).Int(r.group_length)
        .Record(Opcode::kSummaryOffset);
}
std::string Serialize(const DataEnd& r) {
    return Fields().Int(r.data_section_crc).Record(Opcode::kDataEnd);
}

template <>
Header Parse<Header>(std::string_view content) {
    Cursor c(content);
    Header r;
    r.profile = c.String("profile");
    r.library = c.String("library");
    return r;
}
template <>
Footer Parse<Footer>(std::string_view content) {
    Cursor c(content);
    Footer r;
    r.summary_start = c.Int<std::uint64_t>("summary_start");
    r.summary_offset_start = c.Int<std::uint64_t>("summary_offset_start");
    r.summary_crc = c.Int<std::uint32_t>("summary_crc");
    return r;
}
template <>
Schema Parse<Schema>(std::string_view content) {
    Cursor c(content);
    Schema r;
    r.id = c.Int<std::uint16_t>("id");
    r.name = c.String("name");
    r.encoding = c.String("encoding");
    r.data = c.String("data");
    return r;
}
template <>
Channel Parse<Channel>(std::string_view content) {
    Cursor c(content);
    Channel r;
    r.id = c.Int<std::uint16_t>("id");
    r.schema_id = c.Int<std::uint16_t>("schema_id");
    r.topic = c.String("topic");
    r.message_encoding = c.String("message_encoding");
    r.metadata = c.StringMap("metadata");
    return r;
}
template <>
Message Parse<Message>(std::string_view content) {
    Cursor c(content);
    Message r;
    r.channel_id = c.Int<std::uint16_t>("channel_id");
    r.sequence = c.Int<std::uint32_t>("sequence");
    r.log_time = c.Int<std::uint64_t>("log_time");
    r.publish_time = c.Int<std::uint64_t>("publish_time");
    r.data = c.Rest();
    return r;
}
template <>
Chunk Parse<Chunk>(std::string_view content) {
    Cursor c(content);
    Chunk r;
    r.message_start_time = c.Int<std::uint64_t>("message_start_time");
    r.message_end_time = c.Int<std::uint64_t>("message_end_time");
    r.uncompressed_size = c.Int<std::uint64_t>("uncompressed_size");
    r.uncompressed_crc = c.Int<std::uint32_t>("uncompressed_crc");
    r.compression = c.String("compression");
    r.records = std::string(c.Bytes(c.Int<std::uint64_t>("records"), "records"));
    return r;
}
template <>
MessageIndex Parse<MessageIndex>(std::string_view content) {
    Cursor c(content);
    MessageIndex r;
    r.channel_id = c.Int<std::uint16_t>("channel_id");
    Cursor entries(c.Bytes(c.Int<std::uint32_t>("records"), "records"));
    while (!entries.Done()) {
        const auto time = entries.Int<std::uint64_t>("records");
        r.records.emplace_back(time, entries.Int<std::uint64_t>("records"));
    }
    return r;
}
template <>
ChunkIndex Parse<ChunkIndex>(std::string_view content) {
    Cursor c(content);
    ChunkIndex r;
    r.message_start_time = c.Int<std::uint64_t>("message_start_time");
    r.message_end_time = c.Int<std::uint64_t>("message_end_time");
    r.chunk_start_offset = c.Int<std::uint64_t>("chunk_start_offset");
    r.chunk_length = c.Int<std::uint64_t>("chunk_length");
    r.message_index_offsets = c.IdMap("message_index_offsets");
    r.message_index_length = c.Int<std::uint64_t>("message_index_length");
    r.compression = c.String("compression");
    r.compressed_size = c.Int<std::uint64_t>("compressed_size");
    r.uncompressed_size = c.Int<std::uint64_t>("uncompressed_size");
    return r;
}
template <>
Statistics Parse<Statistics>(std::string_view content) {
    Cursor c(content);
    Statistics r;
    r.message_count = c.Int<std::uint64_t>("message_count");
    r.schema_count = c.Int<std::uint16_t>("schema_count");
    r.channel_count = c.Int<std::uint32_t>("channel_count");
    r.attachment_count = c.Int<std::uint32_t>("attachment_count");
    r.metadata_count = c.Int<std::uint32_t>("metadata_count");
    r.chunk_count = c.Int<std::uint32_t>("chunk_count");
    r.message_start_time = c.Int<std::uint64_t>("message_start_time");
    r.message_end_time = c.Int<std::uint64_t>("message_end_time");
    r.channel_message_counts = c.IdMap("channel_message_counts");
    return r;
}
template <>
Metadata Parse<Metadata>(std::string_view content) {
    Cursor c(content);
    Metadata r;
    r.name = c.String("name");
    r.metadata = c.StringMap("metadata");
    return r;
}
template <>
SummaryOffset Parse<SummaryOffset>(std::string_view content) {
    Cursor c(content);
    SummaryOffset r;
    r.group_opcode = c.Int<std::uint8_t>("group_opcode");
    r.group_start = c.Int<std::uint64_t>("group_start");
    r.group_length = c.Int<std::uint64_t>("group_length");
    return r;
}
template <>
DataEnd Parse<DataEnd>(std::string_view content) {
    Cursor c(content);
    return DataEnd{c.Int<std::uint32_t>("data_section_crc")};
}

}  // namespace dynobs::ros2::mcap
