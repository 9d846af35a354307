// The MCAP container (ros2/src/dynobs_ros2/mcap_*): the records' bytes as the specification
// lays them out, round trips through McapWriter and McapReader with each compression, the
// reader's log-time order, topic selection and linear scan, and bad files (cut short, a byte
// flipped, absurd lengths and offsets), each an InputError naming the file.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/writers.hpp"
#include "dynobs_ros2/mcap_compression.hpp"
#include "dynobs_ros2/mcap_reader.hpp"
#include "dynobs_ros2/mcap_writer.hpp"
#include "temp_dir.hpp"

namespace dynobs::ros2 {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

std::string U16(std::uint16_t v) { return {char(v & 0xFF), char(v >> 8)}; }
std::string U32(std::uint32_t v) {
    std::string s;
    for (int i = 0; i < 4; ++i) s.push_back(char((v >> (8 * i)) & 0xFF));
    return s;
}
std::string U64(std::uint64_t v) {
    std::string s;
    for (int i = 0; i < 8; ++i) s.push_back(char((v >> (8 * i)) & 0xFF));
    return s;
}
std::string Str(const std::string& s) { return U32(std::uint32_t(s.size())) + s; }
std::string Rec(std::uint8_t op, const std::string& content) {
    return std::string(1, char(op)) + U64(content.size()) + content;
}
const std::string kMagic("\x89MCAP0\r\n", 8);

/// What a test wrote or read of one message.
struct Sent {
    std::string topic;
    std::uint32_t sequence{0};
    std::uint64_t log_time{0}, publish_time{0};
    std::string data;
    bool operator==(const Sent& o) const {
        return topic == o.topic && sequence == o.sequence && log_time == o.log_time &&
               publish_time == o.publish_time && data == o.data;
    }
};

std::vector<Sent> ReadAll(McapReader& reader) {
    std::vector<Sent> out;
    while (auto m = reader.Next())
        out.push_back({m->channel->topic, m->sequence, m->log_time_ns, m->publish_time_ns,
                       std::move(m->data)});
    return out;
}

/// Three channels on two schemas, `n` messages of 0..`max_bytes` random bytes, log times
/// jittered so that each channel runs a little behind or ahead of the others.
std::vector<Sent> WriteSample(const std::string& path, const McapWriterOptions& options, int n,
                              unsigned seed, int max_bytes = 300) {
    McapWriter writer(path, options);
    const auto s1 = writer.AddSchema("std_msgs/msg/String", "ros2msg", "string data\n");
    const auto s2 = writer.AddSchema("sensor_msgs/msg/Image", "ros2msg", "uint32 height\n");
    const std::vector<std::string> topics{"/a", "/b", "/c"};
    const std::vector<std::uint16_t> ids{
        writer.AddChannel("/a", "cdr", s1, {{"offered_qos_profiles", ""}}),
        writer.AddChannel("/b", "cdr", s2), writer.AddChannel("/c", "cdr", s1)};
    std::mt19937 rng(seed);
    std::vector<Sent> sent;
    for (int i = 0; i < n; ++i) {
        const int c = int(rng() % 3);
        Sent m{topics[c], std::uint32_t(i), 0, 0, std::string(rng() % (max_bytes + 1), '\0')};
        for (char& b : m.data) b = char(rng() % 7);  // compressible
        m.log_time = 1'000'000'000ull + std::uint64_t(i) * 1000 + c * 3000 + rng() % 500;
        m.publish_time = m.log_time - 10;
        writer.Write(ids[c], m.sequence, m.log_time, m.publish_time, m.data);
        sent.push_back(m);
    }
    writer.Close();
    return sent;
}

/// `sent` in log-time order, ties in the order written (which is the file's).
std::vector<Sent> InLogTimeOrder(std::vector<Sent> sent) {
    std::stable_sort(sent.begin(), sent.end(),
                     [](const Sent& a, const Sent& b) { return a.log_time < b.log_time; });
    return sent;
}

std::string Bytes(const std::string& path) { return ReadFile(path); }

/// Opens `bytes` as "x.mcap" and reads every message; the InputError's message, or "".
std::string ReadError(const std::string& bytes, McapReaderOptions options = {}) {
    try {
        McapReader reader = McapReader::FromBytes("x.mcap", bytes, options);
        ReadAll(reader);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

/// The records of the data section, (offset, opcode), from the header on.
std::vector<std::pair<std::uint64_t, std::uint8_t>> Records(const std::string& bytes) {
    std::vector<std::pair<std::uint64_t, std::uint8_t>> records;
    for (std::uint64_t at = 8; at + 9 <= bytes.size() - 8;) {
        std::uint64_t len = 0;
        for (int i = 0; i < 8; ++i) len |= std::uint64_t(std::uint8_t(bytes[at + 1 + i])) << (8 * i);
        records.emplace_back(at, std::uint8_t(bytes[at]));
        at += 9 + len;
    }
    return records;
}
std::uint64_t FirstOf(const std::string& bytes, mcap::Opcode op) {
    for (const auto& [at, code] : Records(bytes))
        if (code == std::uint8_t(op)) return at;
    ADD_FAILURE() << "no " << mcap::OpcodeName(std::uint8_t(op));
    return 0;
}
void Put(std::string& bytes, std::uint64_t at, const std::string& value) {
    bytes.replace(at, value.size(), value);
}

McapWriterOptions Options(McapCompression compression, std::uint64_t chunk = 4096) {
    McapWriterOptions options;
    options.compression = compression;
    options.chunk_size_bytes = chunk;
    return options;
}

TEST(McapFormat, Crc32IsZlibsOnTheStandardCheckString) {
    EXPECT_EQ(mcap::Crc32("123456789"), 0xCBF43926u);
    EXPECT_EQ(mcap::Crc32("6789", mcap::Crc32("12345")), 0xCBF43926u);
    EXPECT_EQ(mcap::Crc32(""), 0u);
}

TEST(McapFormat, HeaderRecordIsOpcodeLengthAndTwoPrefixedStrings) {
    const std::string expected = std::string("\x01", 1) + U64(18) + U32(4) + "ros2" + U32(6) +
                                 "dynobs";
    EXPECT_EQ(mcap::Serialize(mcap::Header{"ros2", "dynobs"}), expected);
}

TEST(McapFormat, MessageAndChannelRecordsHaveTheSpecifiedLayout) {
    const std::string message = mcap::Serialize(mcap::Message{3, 7, 1000, 999, "hi"});
    EXPECT_EQ(message, Rec(0x05, U16(3) + U32(7) + U64(1000) + U64(999) + "hi"));
    const std::string channel = mcap::Serialize(mcap::Channel{2, 1, "/t", "cdr", {{"k", "v"}}});
    EXPECT_EQ(channel, Rec(0x04, U16(2) + U16(1) + Str("/t") + Str("cdr") +
                                     U32(10) + Str("k") + Str("v")));
}

TEST(McapFormat, FileWithoutSummaryHasTheFooterCrcOfItsOwnFields) {
    // The specification's worked value: the CRC of 02 1400000000000000 and 16 zero bytes.
    TempDir dir("mcap");
    McapWriterOptions options;
    options.summary = false;
    McapWriter writer(dir.dir() + "/x.mcap", options);
    writer.Close();
    const std::string bytes = Bytes(dir.dir() + "/x.mcap");
    ASSERT_GE(bytes.size(), 8u + 29u + 13u);
    EXPECT_EQ(bytes.substr(0, 8), kMagic);
    EXPECT_EQ(bytes.substr(bytes.size() - 8), kMagic);
    const std::string footer = bytes.substr(bytes.size() - 8 - 29, 29);
    EXPECT_EQ(footer, Rec(0x02, U64(0) + U64(0) + U32(1875167664u)));
    EXPECT_EQ(bytes.substr(bytes.size() - 8 - 29 - 13, 5), std::string("\x0f\x04\0\0\0", 5));
}

TEST(McapFormat, EveryRecordParsesBackToItself) {
    mcap::ChunkIndex index{1, 2, 3, 4, {{1, 5}, {2, 6}}, 7, "zstd", 8, 9};
    const std::string bytes = mcap::Serialize(index);
    const auto back = mcap::Parse<mcap::ChunkIndex>(std::string_view(bytes).substr(9));
    EXPECT_EQ(back.message_index_offsets, index.message_index_offsets);
    EXPECT_EQ(back.compression, "zstd");
    EXPECT_EQ(back.uncompressed_size, 9u);
    mcap::Statistics stats{10, 2, 3, 0, 0, 4, 100, 200, {{1, 6}, {2, 4}}};
    const std::string s = mcap::Serialize(stats);
    const auto stats_back = mcap::Parse<mcap::Statistics>(std::string_view(s).substr(9));
    EXPECT_EQ(stats_back.channel_message_counts, stats.channel_message_counts);
    EXPECT_EQ(stats_back.message_end_time, 200u);
    const std::string m = mcap::Serialize(mcap::MessageIndex{4, {{10, 0}, {20, 33}}});
    EXPECT_EQ(mcap::Parse<mcap::MessageIndex>(std::string_view(m).substr(9)).records,
              (std::vector<std::pair<std::uint64_t, std::uint64_t>>{{10, 0}, {20, 33}}));
}

TEST(McapFormat, FieldRunningPastItsRecordIsAFormatError) {
    const std::string channel = mcap::Serialize(mcap::Channel{2, 1, "/topic", "cdr", {}});
    for (size_t n = 0; n < channel.size() - 9; ++n)
        EXPECT_THROW(mcap::Parse<mcap::Channel>(std::string_view(channel).substr(9, n)),
                     mcap::FormatError)
            << n;
    const std::string huge = U16(1) + U16(1) + U32(0xFFFFFFFFu) + "x";
    EXPECT_THROW(mcap::Parse<mcap::Channel>(huge), mcap::FormatError);
}

TEST(McapReader, ReadsAFileBuiltByHandFromTheSpecification) {
    // Unchunked, as the specification's "Single Message" diagram, with a data section CRC.
    std::string bytes = kMagic + Rec(0x01, Str("ros2") + Str("by hand")) +
                        Rec(0x03, U16(1) + Str("std_msgs/msg/String") + Str("ros2msg") +
                                      Str("string data")) +
                        Rec(0x04, U16(1) + U16(1) + Str("/chatter") + Str("cdr") + U32(0)) +
                        Rec(0x05, U16(1) + U32(7) + U64(2000) + U64(1999) + "world") +
                        Rec(0x05, U16(1) + U32(6) + U64(1000) + U64(999) + "hello");
    bytes += Rec(0x0F, U32(mcap::Crc32(bytes))) + Rec(0x02, U64(0) + U64(0) + U32(0)) + kMagic;
    McapReader reader = McapReader::FromBytes("hand.mcap", bytes);
    EXPECT_EQ(reader.header().library, "by hand");
    EXPECT_FALSE(reader.indexed());
    ASSERT_EQ(reader.channels().size(), 1u);
    EXPECT_EQ(reader.schemas().at(1).name, "std_msgs/msg/String");
    const std::vector<Sent> read = ReadAll(reader);
    ASSERT_EQ(read.size(), 2u);
    EXPECT_EQ(read[0], (Sent{"/chatter", 6, 1000, 999, "hello"}));
    EXPECT_EQ(read[1], (Sent{"/chatter", 7, 2000, 1999, "world"}));
    bytes[bytes.size() - 8 - 29 - 13 - 1] ^= 0x20;  // "hello" -> "hellO": the data CRC
    EXPECT_NE(ReadError(bytes).find("data end at byte"), std::string::npos) << ReadError(bytes);
}

/// An unchunked file by hand: magic, header, `records`, data end with the data CRC, a footer
/// without summary, magic.
std::string HandFile(const std::string& records) {
    std::string bytes = kMagic + Rec(0x01, Str("ros2") + Str("by hand")) + records;
    bytes += Rec(0x0F, U32(mcap::Crc32(bytes))) + Rec(0x02, U64(0) + U64(0) + U32(0)) + kMagic;
    return bytes;
}
const std::string kChannel1 = Rec(0x04, U16(1) + U16(0) + Str("/t") + Str("cdr") + U32(0));
std::string MessageRecord(std::uint64_t time, const std::string& data) {
    return Rec(0x05, U16(1) + U32(0) + U64(time) + U64(time) + data);
}

TEST(McapReader, SkipsAttachmentsMetadataAndRecordsOfUnknownOpcodes) {
    const std::string attachment = Rec(0x09, U64(5) + U64(0) + Str("calib.yaml") +
                                             Str("text/yaml") + U64(3) + "abc" + U32(0));
    const std::string bytes =
        HandFile(kChannel1 + MessageRecord(20, "b") +
                 mcap::Serialize(mcap::Metadata{"robot", {{"id", "7"}}}) + attachment +
                 Rec(0x80, "an application's own record") + MessageRecord(10, "a"));
    McapReader reader = McapReader::FromBytes("x.mcap", bytes);
    const std::vector<Sent> read = ReadAll(reader);
    ASSERT_EQ(read.size(), 2u);
    EXPECT_EQ(read[0].data, "a");
    EXPECT_EQ(read[1].data, "b");
}

TEST(McapReader, ChannelDefinedTwiceDifferentlyIsAnInputError) {
    const std::string other = Rec(0x04, U16(1) + U16(0) + Str("/u") + Str("cdr") + U32(0));
    const std::string bytes = HandFile(kChannel1 + kChannel1 + other);
    const std::uint64_t at = 8 + 9 + 4 + 4 + 4 + 7 + 2 * kChannel1.size();
    EXPECT_EQ(ReadError(bytes), "x.mcap: channel at byte " + std::to_string(at) +
                                    ": channel 1 defined twice, differently");
}

TEST(McapReader, MessageOnAChannelNotYetDefinedIsAnInputError) {
    const std::string error = ReadError(HandFile(MessageRecord(1, "x") + kChannel1));
    EXPECT_EQ(error.rfind("x.mcap: message at byte 36: a message on channel 1, which no channel", 0),
              0u)
        << error;
}

TEST(McapWriter, DefaultsAreRos2ZstdOneMebibyteChunksWithSummary) {
    const McapWriterOptions options;
    EXPECT_EQ(options.profile, "ros2");
    EXPECT_EQ(options.library, "dynobs");
    EXPECT_EQ(options.chunk_size_bytes, 1u << 20);
    EXPECT_EQ(options.compression, McapCompression::kZstd);
    EXPECT_TRUE(options.summary);
    EXPECT_EQ(Validate(options), "");
    McapWriterOptions tiny;
    tiny.chunk_size_bytes = 10;
    EXPECT_NE(Validate(tiny).find("chunk_size_bytes"), std::string::npos);
    EXPECT_EQ(McapCompressionName(McapCompression::kNone), "");
    EXPECT_EQ(McapCompressionName(McapCompression::kLz4), "lz4");
}

TEST(McapWriter, WritesThePartialFileAndRenamesItOnClose) {
    TempDir dir("mcap");
    const std::string path = dir.dir() + "/out.mcap";
    {
        McapWriter writer(path);
        writer.Write(writer.AddChannel("/t", "cdr", 0), 0, 1, 1, "x");
        EXPECT_TRUE(fs::exists(PartialPath(path)));
        EXPECT_FALSE(fs::exists(path));
    }  // no Close: nothing is left
    EXPECT_FALSE(fs::exists(PartialPath(path)));
    EXPECT_FALSE(fs::exists(path));
    McapWriter writer(path);
    writer.Close();
    EXPECT_TRUE(fs::exists(path));
    EXPECT_FALSE(fs::exists(PartialPath(path)));
    EXPECT_THROW(writer.Close(), std::logic_error);
}

TEST(McapWriter, RefusesUnknownChannelsAndSchemas) {
    TempDir dir("mcap");
    McapWriter writer(dir.dir() + "/x.mcap");
    EXPECT_THROW(writer.AddChannel("/t", "cdr", 3), std::invalid_argument);
    EXPECT_THROW(writer.Write(1, 0, 0, 0, ""), std::invalid_argument);
    EXPECT_THROW(McapWriter(dir.dir() + "/no/such/dir/x.mcap"), InputError);
}

class McapRoundTrip : public ::testing::TestWithParam<McapCompression> {};

TEST_P(McapRoundTrip, EveryMessageComesBackInLogTimeOrder) {
    TempDir dir("mcap");
    const std::string path = dir.dir() + "/x.mcap";
    const std::vector<Sent> sent = WriteSample(path, Options(GetParam()), 600, 11);
    McapReader reader(path);
    EXPECT_TRUE(reader.indexed());
    EXPECT_EQ(reader.header().profile, "ros2");
    EXPECT_EQ(reader.header().library, "dynobs");
    ASSERT_EQ(reader.channels().size(), 3u);
    EXPECT_EQ(reader.channels().at(1).metadata.at("offered_qos_profiles"), "");
    EXPECT_EQ(reader.schemas().at(2).name, "sensor_msgs/msg/Image");
    ASSERT_TRUE(reader.statistics());
    EXPECT_EQ(reader.statistics()->message_count, 600u);
    EXPECT_GT(reader.statistics()->chunk_count, 10u);
    EXPECT_EQ(ReadAll(reader), InLogTimeOrder(sent));
}

INSTANTIATE_TEST_SUITE_P(McapCompressions, McapRoundTrip,
                         ::testing::Values(McapCompression::kNone, McapCompression::kLz4,
                                           McapCompression::kZstd),
                         [](const auto& info) {
                             const std::string name = McapCompressionName(info.param);
                             return name.empty() ? std::string("none") : name;
                         });

TEST(McapReader, ManyMessagesAcrossHundredsOfChunks) {
    TempDir dir("mcap");
    const std::string path = dir.dir() + "/x.mcap";
    const std::vector<Sent> sent = WriteSample(path, Options(McapCompression::kLz4, 1024), 5000,
                                               3, 200);
    McapReader reader(path);
    EXPECT_GT(reader.statistics()->chunk_count, 300u);
    EXPECT_EQ(ReadAll(reader), InLogTimeOrder(sent));
}

TEST(McapReader, ChannelsWrittenOutOfStepInterleaveByLogTime) {
    // /late is written a second behind /early, so chunks overlap in time.
    TempDir dir("mcap");
    const std::string path = dir.dir() + "/x.mcap";
    McapWriter writer(path, Options(McapCompression::kZstd, 1024));
    const auto early = writer.AddChannel("/early", "cdr", 0);
    const auto late = writer.AddChannel("/late", "cdr", 0);
    std::vector<Sent> sent;
    for (std::uint32_t i = 0; i < 400; ++i) {
        const std::uint64_t t = 10'000'000'000ull + i * 10'000'000ull;
        writer.Write(early, i, t, t, std::string(40, 'e'));
        sent.push_back({"/early", i, t, t, std::string(40, 'e')});
        const std::uint64_t t_late = t - 1'000'000'000ull;
        writer.Write(late, i, t_late, t_late, std::string(40, 'l'));
        sent.push_back({"/late", i, t_late, t_late, std::string(40, 'l')});
    }
    writer.Close();
    McapReader reader(path);
    const std::vector<Sent> read = ReadAll(reader);
    ASSERT_EQ(read.size(), sent.size());
    EXPECT_TRUE(std::is_sorted(read.begin(), read.end(), [](const Sent& a, const Sent& b) {
        return a.log_time < b.log_time;
    }));
    EXPECT_EQ(read, InLogTimeOrder(sent));
}

TEST(McapReader, SelectedTopicsOnlyAndSelectStartsOver) {
    TempDir dir("mcap");
    const std::string path = dir.dir() + "/x.mcap";
    const std::vector<Sent> sent = WriteSample(path, Options(McapCompression::kZstd), 900, 5);
    McapReader reader(path);
    reader.Select({"/b", "/c"});
    std::vector<Sent> expected;
    for (const Sent& m : InLogTimeOrder(sent))
        if (m.topic != "/a") expected.push_back(m);
    EXPECT_EQ(ReadAll(reader), expected);
    reader.Select({"/none"});
    EXPECT_FALSE(reader.Next());
    reader.Select();
    EXPECT_EQ(ReadAll(reader).size(), sent.size());
}

TEST(McapReader, FileWithoutSummaryIsReadByALinearScan) {
    TempDir dir("mcap");
    const std::string path = dir.dir() + "/x.mcap";
    McapWriterOptions options = Options(McapCompression::kLz4);
    options.summary = false;
    const std::vector<Sent> sent = WriteSample(path, options, 700, 9);
    McapReader reader(path);
    EXPECT_FALSE(reader.indexed());
    EXPECT_FALSE(reader.statistics());
    EXPECT_EQ(reader.channels().size(), 3u);
    EXPECT_EQ(reader.schemas().size(), 2u);
    EXPECT_EQ(ReadAll(reader), InLogTimeOrder(sent));
    reader.Select({"/a"});
    for (const Sent& m : ReadAll(reader)) EXPECT_EQ(m.topic, "/a");
}

TEST(McapReader, FileWithoutMessagesHasNone) {
    TempDir dir("mcap");
    const std::string path = dir.dir() + "/x.mcap";
    {
        McapWriter writer(path);
        writer.AddChannel("/t", "cdr", writer.AddSchema("a/msg/B", "ros2msg", ""));
        writer.Close();
    }
    McapReader reader(path);
    EXPECT_FALSE(reader.Next());
    EXPECT_EQ(reader.channels().at(1).topic, "/t");
}

TEST(McapReader, MissingFileIsAnInputErrorNamingIt) {
    try {
        McapReader reader("/nonexistent/x.mcap");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/x.mcap: ", 0), 0u) << e.what();
    }
}

/// A small recording (a few kB, several chunks) for the bad-file tests.
std::string SmallFile(McapCompression compression, bool summary = true) {
    TempDir dir("mcap");
    McapWriterOptions options = Options(compression, 1024);
    options.summary = summary;
    WriteSample(dir.dir() + "/x.mcap", options, 60, 21, 60);
    return Bytes(dir.dir() + "/x.mcap");
}

TEST(McapReader, FileCutShortAnywhereIsTruncated) {
    for (const bool summary : {true, false}) {
        const std::string bytes = SmallFile(McapCompression::kZstd, summary);
        for (size_t n = 0; n < bytes.size(); ++n) {
            const std::string error = ReadError(bytes.substr(0, n));
            ASSERT_EQ(error.rfind("x.mcap: truncated", 0), 0u) << n << ": " << error;
        }
        EXPECT_NE(ReadError(bytes.substr(0, bytes.size() / 2)).find("no footer"),
                  std::string::npos);
        EXPECT_EQ(ReadError(bytes), "");
    }
}

TEST(McapReader, AnyFlippedByteIsAnInputError) {
    for (const auto compression : {McapCompression::kNone, McapCompression::kZstd}) {
        const std::string bytes = SmallFile(compression);
        std::mt19937 rng(17);
        for (size_t at = 0; at < bytes.size(); ++at) {
            std::string bad = bytes;
            bad[at] = char(bad[at] ^ (1 + rng() % 255));
            const std::string error = ReadError(bad);
            ASSERT_EQ(error.rfind("x.mcap: ", 0), 0u) << "byte " << at << ": " << error;
        }
    }
}

TEST(McapReader, FlippedByteInAChunkIsItsCrcMismatch) {
    const std::string bytes = SmallFile(McapCompression::kNone);
    const std::uint64_t chunk = FirstOf(bytes, mcap::Opcode::kChunk);
    std::string bad = bytes;
    bad[chunk + 9 + 80] ^= 0x01;  // inside its records
    McapReaderOptions options;
    options.check_data_crc = false;
    EXPECT_EQ(ReadError(bad, options), "x.mcap: chunk at byte " + std::to_string(chunk) +
                                           ": CRC mismatch (the file is corrupt)");
}

TEST(McapReader, RandomCorruptionWithoutTheDataCrcIsAnErrorOrReads) {
    // Bytes outside the chunks' CRCs (message indexes, record prefixes...) then go unchecked
    // or are caught by a bound: never a crash, only an InputError or the messages.
    McapReaderOptions options;
    options.check_data_crc = false;
    const std::vector<std::string> files{SmallFile(McapCompression::kLz4, true),
                                         SmallFile(McapCompression::kNone, false)};
    std::mt19937 rng(5);
    int errors = 0;
    for (int i = 0; i < 600; ++i) {
        std::string bad = files[size_t(i) % 2];
        for (int k = 0; k < 3; ++k) bad[rng() % bad.size()] = char(rng());
        const std::string error = ReadError(bad, options);
        EXPECT_TRUE(error.empty() || error.rfind("x.mcap: ", 0) == 0) << error;
        errors += !error.empty();
    }
    EXPECT_GT(errors, 300);
}

TEST(McapReader, BadMagicIsNotAnMcapFile) {
    std::string bytes = SmallFile(McapCompression::kNone);
    bytes[1] = 'X';
    EXPECT_EQ(ReadError(bytes), "x.mcap: not an MCAP file (it does not start with the MCAP magic)");
    EXPECT_EQ(ReadError("PK\x03\x04 a zip file, not a recording"),
              "x.mcap: not an MCAP file (it does not start with the MCAP magic)");
    std::string tail = SmallFile(McapCompression::kNone);
    tail[tail.size() - 1] = 'X';
    EXPECT_NE(ReadError(tail).find("truncated"), std::string::npos);
}

TEST(McapReader, AbsurdLengthsAndOffsetsAreInputErrors) {
    McapReaderOptions no_crc;
    no_crc.check_data_crc = false;
    const std::string bytes = SmallFile(McapCompression::kZstd, false);
    const std::uint64_t chunk = FirstOf(bytes, mcap::Opcode::kChunk);
    // A record length past the end of the file.
    std::string bad = bytes;
    Put(bad, chunk + 1, U64(~0ull));
    EXPECT_NE(ReadError(bad, no_crc).find("chunk at byte " + std::to_string(chunk) +
                                          ": its 18446744073709551615 bytes run past"),
              std::string::npos)
        << ReadError(bad, no_crc);
    // A chunk that claims 400 MiB uncompressed: refused once decompressed, not allocated.
    bad = bytes;
    Put(bad, chunk + 9 + 16, U64(400ull << 20));
    EXPECT_NE(ReadError(bad, no_crc).find("zstd data of"), std::string::npos)
        << ReadError(bad, no_crc);
    // More than the reader accepts.
    Put(bad, chunk + 9 + 16, U64(1ull << 40));
    EXPECT_NE(ReadError(bad, no_crc).find("bytes uncompressed, more than"), std::string::npos);
    // A header whose strings claim 4 GiB.
    bad = bytes;
    Put(bad, 8 + 9, U32(0xFFFFFFFFu));
    EXPECT_NE(ReadError(bad, no_crc).find("header at byte 8: field 'profile'"), std::string::npos)
        << ReadError(bad, no_crc);
}

TEST(McapReader, SummaryOffsetsAreCheckedAgainstTheFile) {
    std::string bytes = SmallFile(McapCompression::kLz4);
    const std::uint64_t footer = bytes.size() - 8 - 29;
    Put(bytes, footer + 9 + 16, U32(0));  // no summary CRC: the offsets alone must hold
    std::uint64_t index_at = 0;
    std::uint64_t summary_start = 0;
    for (int i = 0; i < 8; ++i) summary_start |= std::uint64_t(std::uint8_t(bytes[footer + 9 + i])) << (8 * i);
    for (std::uint64_t at = summary_start; at < footer;) {
        std::uint64_t len = 0;
        for (int i = 0; i < 8; ++i) len |= std::uint64_t(std::uint8_t(bytes[at + 1 + i])) << (8 * i);
        if (bytes[at] == 0x08 && index_at == 0) index_at = at;
        at += 9 + len;
    }
    ASSERT_NE(index_at, 0u);
    EXPECT_EQ(ReadError(bytes), "");
    std::string bad = bytes;
    Put(bad, index_at + 9 + 16, U64(1ull << 50));  // chunk_start_offset
    EXPECT_NE(ReadError(bad).find("the chunk lies outside the data section"), std::string::npos)
        << ReadError(bad);
    bad = bytes;
    Put(bad, index_at + 9, U64(5));  // message_start_time: no longer its chunk's
    EXPECT_NE(ReadError(bad).find("does not match its chunk index"), std::string::npos)
        << ReadError(bad);
    bad = bytes;
    Put(bad, footer + 9, U64(bytes.size() * 2));  // summary_start
    EXPECT_NE(ReadError(bad).find("footer at byte " + std::to_string(footer)), std::string::npos)
        << ReadError(bad);
}

/// The seed corpus of fuzz/fuzz_mcap.cpp, a few kB each: chunked with each compression, with
/// and without a summary, empty, and messages outside chunks.
void WriteSeeds(const std::string& dir) {
    fs::create_directories(dir);
    for (const auto c : {McapCompression::kNone, McapCompression::kLz4, McapCompression::kZstd}) {
        const std::string name = McapCompressionName(c).empty() ? "none" : McapCompressionName(c);
        WriteSample(dir + "/chunks_" + name + ".mcap", Options(c, 1024), 40, 1, 80);
    }
    McapWriterOptions options = Options(McapCompression::kZstd, 1024);
    options.summary = false;
    WriteSample(dir + "/no_summary_zstd.mcap", options, 40, 2, 80);
    McapWriter empty(dir + "/empty.mcap");
    empty.AddChannel("/t", "cdr", empty.AddSchema("std_msgs/msg/Empty", "ros2msg", ""));
    empty.Close();
    std::string loose = kMagic + mcap::Serialize(mcap::Header{"ros2", "seed"}) +
                        mcap::Serialize(mcap::Schema{1, "std_msgs/msg/String", "ros2msg", "string data"}) +
                        mcap::Serialize(mcap::Channel{1, 1, "/chatter", "cdr", {}});
    for (std::uint32_t i = 0; i < 8; ++i)
        loose += mcap::Serialize(mcap::Message{1, i, 100 - i, 100 - i, "msg" + std::to_string(i)});
    loose += mcap::Serialize(mcap::DataEnd{mcap::Crc32(loose)});
    loose += mcap::Serialize(mcap::Footer{0, 0, 0}) + kMagic;
    WriteFile(dir + "/loose_messages.mcap", loose);
}

TEST(McapSeeds, DISABLED_WriteTheFuzzSeedCorpus) {
    // build/tests/test_mcap --gtest_also_run_disabled_tests --gtest_filter='McapSeeds.*'
    WriteSeeds(std::string(DYNOBS_SOURCE_DIR) + "/fuzz/corpus/mcap");
}

TEST(McapSeeds, EveryCommittedSeedReadsWhole) {
    const fs::path dir = fs::path(DYNOBS_SOURCE_DIR) / "fuzz/corpus/mcap";
    ASSERT_TRUE(fs::is_directory(dir));
    int files = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        McapReader reader(entry.path().string());
        EXPECT_FALSE(reader.channels().empty()) << entry.path();
        ReadAll(reader);
        ++files;
    }
    EXPECT_GE(files, 5);
}

TEST(McapCompression, RoundTripsAndRefusesWrongSizes) {
    std::string text(100000, 'a');
    for (size_t i = 0; i < text.size(); i += 7) text[i] = char('a' + i % 13);
    for (const std::string c : {"", "lz4", "zstd"}) {
        const std::string packed = mcap::Compress(c, text);
        EXPECT_EQ(mcap::Decompress(c, packed, text.size()), text) << c;
        EXPECT_THROW(mcap::Decompress(c, packed, text.size() - 1), mcap::FormatError) << c;
        EXPECT_THROW(mcap::Decompress(c, packed, text.size() + 1), mcap::FormatError) << c;
        EXPECT_THROW(mcap::Decompress(c, packed.substr(0, packed.size() / 2), text.size()),
                     mcap::FormatError)
            << c;
    }
    EXPECT_THROW(mcap::Decompress("bz2", "x", 1), mcap::FormatError);
    EXPECT_EQ(mcap::Decompress("zstd", mcap::Compress("zstd", ""), 0), "");
    EXPECT_EQ(mcap::Decompress("lz4", mcap::Compress("lz4", ""), 0), "");
}

TEST(McapCompression, OneDecompressorReadsChunkAfterChunkAndAfterAnError) {
    mcap::Decompressor decompressor;
    for (const std::string c : {"lz4", "zstd", "lz4", "zstd"}) {
        const std::string text = "chunk of " + c + std::string(5000, 'x');
        const std::string packed = mcap::Compress(c, text);
        EXPECT_THROW(decompressor.Decompress(c, packed.substr(0, packed.size() - 3), text.size()),
                     mcap::FormatError);
        EXPECT_EQ(decompressor.Decompress(c, packed, text.size()), text) << c;
    }
}

TEST(McapCompression, ZstdFrameDeclaringAHugeWindowIsRefused) {
    // Five bytes in a raw block, under a frame header that declares a 128 MiB window (no
    // content size): zstd would allocate the window. 2 MiB windows pass, whatever the size.
    std::string frame("\x28\xb5\x2f\xfd\x00\x88\x29\x00\x00hello", 14);
    EXPECT_THROW(mcap::Decompress("zstd", frame, 5), mcap::FormatError);
    frame[5] = '\x58';
    EXPECT_EQ(mcap::Decompress("zstd", frame, 5), "hello");
}

}  // namespace
}  // namespace dynobs::ros2
