#pragma once
/// The MCAP container format, major version 0 (the public specification, https://mcap.dev/spec):
/// <magic><Header><data section>[<summary section>][<summary offset section>]<Footer><magic>,
/// each section a sequence of records <opcode uint8><content length uint64><content>, all
/// integers little-endian. Strings and byte fields carry a uint32 byte length (a chunk's records
/// a uint64 one); maps and arrays a uint32 byte length, then their entries. This header holds
/// the records as plain structs, their serialisation (whole records) and their parsing (a
/// record's content); mcap_writer.hpp and mcap_reader.hpp build the files on them.
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace dynobs::ros2::mcap {

/// 0x89 "MCAP" '0' (the major version) "\r\n", at both ends of the file.
inline constexpr std::string_view kMagic{"\x89MCAP0\r\n", 8};
/// Opcode (1) and content length (8) before every record's content.
inline constexpr std::uint64_t kRecordPrefixBytes = 9;
/// A Footer record, prefix included (its content is 8 + 8 + 4 bytes and never extended).
inline constexpr std::uint64_t kFooterRecordBytes = kRecordPrefixBytes + 20;
/// A Data End record, prefix included (its content is 4 bytes and never extended).
inline constexpr std::uint64_t kDataEndRecordBytes = kRecordPrefixBytes + 4;

enum class Opcode : std::uint8_t {
    kHeader = 0x01, kFooter = 0x02, kSchema = 0x03, kChannel = 0x04, kMessage = 0x05,
    kChunk = 0x06, kMessageIndex = 0x07, kChunkIndex = 0x08, kAttachment = 0x09,
    kAttachmentIndex = 0x0A, kStatistics = 0x0B, kMetadata = 0x0C, kMetadataIndex = 0x0D,
    kSummaryOffset = 0x0E, kDataEnd = 0x0F,
};
/// "chunk", "message index", ...; "record 0x83" for an opcode the specification does not define.
std::string OpcodeName(std::uint8_t opcode);

/// A record's content does not parse (a field runs past its end...); what() says which field.
/// The reader turns it into an InputError naming the file, the record and its byte offset.
class FormatError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

using KeyValues = std::map<std::string, std::string>;

struct Header { std::string profile, library; };
struct Footer { std::uint64_t summary_start{0}, summary_offset_start{0}; std::uint32_t summary_crc{0}; };
/// A message schema; id 0 is reserved (no schema).
struct Schema { std::uint16_t id{0}; std::string name, encoding, data; };
struct Channel {
    std::uint16_t id{0}, schema_id{0};
    std::string topic, message_encoding;
    KeyValues metadata;  ///< ros2 profile: offered_qos_profiles
};
/// Times are nanoseconds since an epoch the recording chooses (ROS 2: the Unix epoch).
struct Message {
    std::uint16_t channel_id{0};
    std::uint32_t sequence{0};
    std::uint64_t log_time{0}, publish_time{0};
    std::string data;
};
/// A batch of Schema, Channel and Message records, `records` compressed with `compression`
/// ("", "lz4" (LZ4 frame) or "zstd"); the CRC-32 is of the uncompressed records (0: none).
struct Chunk {
    std::uint64_t message_start_time{0}, message_end_time{0}, uncompressed_size{0};
    std::uint32_t uncompressed_crc{0};
    std::string compression, records;
};
/// After each chunk, one per channel in it: (log time, offset of the message record in the
/// uncompressed records).
struct MessageIndex {
    std::uint16_t channel_id{0};
    std::vector<std::pair<std::uint64_t, std::uint64_t>> records;
};
struct ChunkIndex {
    std::uint64_t message_start_time{0}, message_end_time{0};
    std::uint64_t chunk_start_offset{0}, chunk_length{0};  ///< the chunk record, prefix included
    std::map<std::uint16_t, std::uint64_t> message_index_offsets;  ///< channel -> file offset
    std::uint64_t message_index_length{0};
    std::string compression;
    std::uint64_t compressed_size{0}, uncompressed_size{0};
};
struct Statistics {
    std::uint64_t message_count{0};
    std::uint16_t schema_count{0};
    std::uint32_t channel_count{0}, attachment_count{0}, metadata_count{0}, chunk_count{0};
    std::uint64_t message_start_time{0}, message_end_time{0};
    std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};
struct Metadata { std::string name; KeyValues metadata; };
/// Where the summary records of one opcode lie (file offsets, prefixes included).
struct SummaryOffset { std::uint8_t group_opcode{0}; std::uint64_t group_start{0}, group_length{0}; };
/// The CRC-32 of the file from its first byte (the magic) to this record (0: none).
struct DataEnd { std::uint32_t data_section_crc{0}; };

/// Whole records: opcode, content length, content.
std::string Serialize(const Header& r);
std::string Serialize(const Footer& r);
std::string Serialize(const Schema& r);
std::string Serialize(const Channel& r);
std::string Serialize(const Message& r);
std::string Serialize(const Chunk& r);
std::string Serialize(const MessageIndex& r);
std::string Serialize(const ChunkIndex& r);
std::string Serialize(const Statistics& r);
std::string Serialize(const Metadata& r);
std::string Serialize(const SummaryOffset& r);
std::string Serialize(const DataEnd& r);

/// A record's content (after its 9-byte prefix) as the struct; FormatError when a field does
/// not fit. Fields after the known ones are ignored (the specification lets records grow).
template <typename Record>
Record Parse(std::string_view content);
template <>
Header Parse<Header>(std::string_view content);
template <>
Footer Parse<Footer>(std::string_view content);
template <>
Schema Parse<Schema>(std::string_view content);
template <>
Channel Parse<Channel>(std::string_view content);
template <>
Message Parse<Message>(std::string_view content);
template <>
Chunk Parse<Chunk>(std::string_view content);
template <>
MessageIndex Parse<MessageIndex>(std::string_view content);
template <>
ChunkIndex Parse<ChunkIndex>(std::string_view content);
template <>
Statistics Parse<Statistics>(std::string_view content);
template <>
Metadata Parse<Metadata>(std::string_view content);
template <>
SummaryOffset Parse<SummaryOffset>(std::string_view content);
template <>
DataEnd Parse<DataEnd>(std::string_view content);

/// CRC-32 (ISO-HDLC, as zlib: reflected 0xEDB88320, initial and final xor 0xFFFFFFFF) of
/// `bytes`, continuing from `crc` (the value of the bytes before; 0 for none).
std::uint32_t Crc32(std::string_view bytes, std::uint32_t crc = 0);

}  // namespace dynobs::ros2::mcap
