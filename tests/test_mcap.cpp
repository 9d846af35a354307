// The MCAP container (ros2/src/dynobs_ros2/mcap_*): the records' bytes as the specification
// lays them out, their parsing, CRC-32 and the chunk compressions.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "dynobs_ros2/mcap_compression.hpp"
#include "dynobs_ros2/mcap_format.hpp"

namespace dynobs::ros2 {
namespace {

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

}  // namespace
}  // namespace dynobs::ros2
