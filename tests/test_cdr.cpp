// CDR (XCDR1) writer and reader: hand-derived bytes, alignment, endianness, hostile lengths.
#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <stdexcept>

#include "dynobs_ros2/cdr.hpp"

namespace dynobs::ros2 {
namespace {

using Bytes = std::vector<std::uint8_t>;

std::string ErrorOf(const std::function<void()>& action) {
    try {
        action();
    } catch (const InputError& error) {
        return error.what();
    }
    return "(no InputError)";
}

TEST(Cdr, WriterStartsWithTheLittleEndianEncapsulationHeader) {
    CdrWriter writer;
    EXPECT_EQ(writer.Take(), (Bytes{0x00, 0x01, 0x00, 0x00}));
    CdrWriter big(CdrEndian::kBig);
    EXPECT_EQ(big.Take(), (Bytes{0x00, 0x00, 0x00, 0x00}));
}

TEST(Cdr, PrimitivesAlignToTheirSizeCountedAfterTheHeader) {
    CdrWriter writer;
    writer.Put(std::uint8_t{7});                    // offset 0
    writer.Put(std::uint16_t{0x0201});              // padded to 2
    writer.Put(std::uint32_t{0x06050403});          // offset 4
    writer.Put(std::uint8_t{8});                    // offset 8
    writer.Put(std::uint64_t{0x100f0e0d0c0b0a09});  // padded to 16, not to 8 + 4 = 12
    EXPECT_EQ(writer.Take(), (Bytes{0, 1,  0,  0,   //
                                    7, 0,  1,  2,  3,  4,  5,  6, 8, 0, 0, 0, 0, 0, 0, 0,  //
                                    9, 10, 11, 12, 13, 14, 15, 16}));
}

TEST(Cdr, A64BitValueRightAfterTheHeaderIsNotPadded) {
    CdrWriter writer;
    writer.Put(1.0);
    EXPECT_EQ(writer.Take(), (Bytes{0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0xf0, 0x3f}));
}

TEST(Cdr, StringsCountTheirNulAndBoolsAreOneByte) {
    CdrWriter writer;
    writer.Put(true);
    writer.Put(std::string("ab"));
    writer.Put(std::string());
    EXPECT_EQ(writer.Take(), (Bytes{0, 1, 0, 0, 1, 0, 0, 0, 3, 0, 0, 0, 'a', 'b', 0,  //
                                    0, 1, 0, 0, 0, 0}));
}

TEST(Cdr, SequencesHaveACountAndFixedArraysNone) {
    CdrWriter writer;
    writer.PutSequence(std::vector<std::uint16_t>{1, 2});
    writer.PutArray(std::array<std::uint8_t, 3>{4, 5, 6});
    EXPECT_EQ(writer.Take(), (Bytes{0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 2, 0, 4, 5, 6}));
}

TEST(Cdr, AnEmptySequenceAddsNoPaddingAfterItsCount) {
    CdrWriter writer;
    writer.PutSequence(std::vector<double>{});
    writer.Put(std::uint8_t{9});
    EXPECT_EQ(writer.Take(), (Bytes{0, 1, 0, 0, 0, 0, 0, 0, 9}));
}

TEST(Cdr, BigEndianWriterSwapsEveryPrimitive) {
    CdrWriter writer(CdrEndian::kBig);
    writer.Put(std::uint32_t{0x01020304});
    writer.PutSequence(std::vector<std::int16_t>{0x0506});
    EXPECT_EQ(writer.Take(), (Bytes{0, 0, 0, 0, 1, 2, 3, 4, 0, 0, 0, 1, 5, 6}));
}

TEST(Cdr, TooLongASequenceForAUint32CountIsRefused) {
    CdrWriter writer;
    EXPECT_THROW(writer.PutLength(std::size_t{1} << 32), std::length_error);
}

TEST(Cdr, ReaderReadsBothEndiannesses) {
    const Bytes little{0, 1, 0, 0, 4, 3, 2, 1, 3, 0, 0, 0, 'h', 'i', 0};
    const Bytes big{0, 0, 0, 0, 1, 2, 3, 4, 0, 0, 0, 3, 'h', 'i', 0};
    for (const Bytes& bytes : {little, big}) {
        CdrReader reader(bytes.data(), bytes.size(), "test/msg/T");
        std::uint32_t value = 0;
        std::string text;
        reader.Get("value", value);
        reader.Get("text", text);
        EXPECT_EQ(value, 0x01020304u);
        EXPECT_EQ(text, "hi");
        EXPECT_EQ(reader.remaining(), 0u);
    }
    EXPECT_EQ(CdrReader(big.data(), big.size(), "T").endian(), CdrEndian::kBig);
    EXPECT_EQ(CdrReader(little.data(), little.size(), "T").endian(), CdrEndian::kLittle);
}

TEST(Cdr, ReaderRoundTripsWhatTheWriterWrote) {
    for (CdrEndian endian : {CdrEndian::kLittle, CdrEndian::kBig}) {
        CdrWriter writer(endian);
        writer.Put(std::int8_t{-3});
        writer.Put(-1.5);
        writer.Put(false);
        writer.Put(std::int64_t{-1234567890123});
        writer.PutSequence(std::vector<float>{1.25f, -2.5f});
        writer.PutArray(std::array<std::int32_t, 2>{-7, 7});
        const Bytes bytes = writer.Take();
        CdrReader reader(bytes.data(), bytes.size(), "T");
        std::int8_t a = 0;
        double b = 0;
        bool c = true;
        std::int64_t d = 0;
        std::vector<float> e;
        std::array<std::int32_t, 2> f{};
        reader.Get("a", a);
        reader.Get("b", b);
        reader.Get("c", c);
        reader.Get("d", d);
        reader.GetSequence("e", e);
        reader.GetArray("f", f);
        EXPECT_EQ(a, -3);
        EXPECT_EQ(b, -1.5);
        EXPECT_FALSE(c);
        EXPECT_EQ(d, -1234567890123);
        EXPECT_EQ(e, (std::vector<float>{1.25f, -2.5f}));
        EXPECT_EQ(f, (std::array<std::int32_t, 2>{-7, 7}));
        EXPECT_EQ(reader.remaining(), 0u);
    }
}

TEST(Cdr, AMissingOrUnknownHeaderIsAnInputError) {
    const Bytes short_message{0, 1, 0};
    EXPECT_EQ(ErrorOf([&] { CdrReader(short_message.data(), 3, "pkg/msg/T"); }),
              "CDR: pkg/msg/T: a message of 3 bytes has no 4-byte encapsulation header");
    const Bytes parameter_list{0, 3, 0, 0};  // PL_CDR_LE: not what ROS 2 writes
    EXPECT_NE(ErrorOf([&] {
                  CdrReader(parameter_list.data(), 4, "pkg/msg/T");
              }).find("CDR: pkg/msg/T: encapsulation 0 3 is not plain CDR"),
              std::string::npos);
    EXPECT_EQ(ErrorOf([&] { CdrReader(nullptr, 0, "T"); }),
              "CDR: T: a message of 0 bytes has no 4-byte encapsulation header");
}

TEST(Cdr, ReadingPastTheEndNamesTheField) {
    const Bytes bytes{0, 1, 0, 0, 1, 2};
    CdrReader reader(bytes.data(), bytes.size(), "pkg/msg/T");
    reader.Enter("inner");
    std::uint32_t value = 0;
    EXPECT_EQ(ErrorOf([&] { reader.Get("value", value); }),
              "CDR: pkg/msg/T.inner.value: needs 4 bytes at offset 4, the message ends at 6");
}

TEST(Cdr, EndingInsideThePaddingIsAnInputError) {
    const Bytes bytes{0, 1, 0, 0, 1, 0};
    CdrReader reader(bytes.data(), bytes.size(), "T");
    std::uint8_t byte = 0;
    double value = 0;
    reader.Get("byte", byte);
    EXPECT_EQ(ErrorOf([&] { reader.Get("value", value); }),
              "CDR: T.value: the message ends (6 bytes) in its padding");
}

TEST(Cdr, ACountLargerThanTheBytesLeftIsRefusedBeforeAnyAllocation) {
    const Bytes bytes{0, 1, 0, 0, 0xff, 0xff, 0xff, 0xff, 1, 2};
    CdrReader reader(bytes.data(), bytes.size(), "pkg/msg/T");
    std::vector<std::uint8_t> data;
    EXPECT_EQ(ErrorOf([&] { reader.GetSequence("data", data); }),
              "CDR: pkg/msg/T.data: a sequence of 4294967295 bytes in a message of 10 bytes "
              "(2 left)");
    CdrReader doubles(bytes.data(), bytes.size(), "T");
    std::vector<double> values;
    EXPECT_NE(ErrorOf([&] {
                  doubles.GetSequence("values", values);
              }).find("a sequence of 4294967295 elements of 8 bytes"),
              std::string::npos);
    CdrReader nested(bytes.data(), bytes.size(), "T");
    nested.Enter("points", 3);
    EXPECT_EQ(ErrorOf([&] { nested.GetLength("colors", 0); }),
              "CDR: T.points[3].colors: a sequence of 4294967295 messages in a message of 10 "
              "bytes (2 left)");
}

TEST(Cdr, AStringMustEndWithItsNul) {
    const Bytes bytes{0, 1, 0, 0, 2, 0, 0, 0, 'a', 'b'};
    CdrReader reader(bytes.data(), bytes.size(), "T");
    std::string text;
    EXPECT_EQ(ErrorOf([&] { reader.Get("name", text); }),
              "CDR: T.name: a string without its terminating NUL");
}

TEST(Cdr, AStringOfLengthZeroReadsAsEmpty) {
    const Bytes bytes{0, 1, 0, 0, 0, 0, 0, 0};
    CdrReader reader(bytes.data(), bytes.size(), "T");
    std::string text = "x";
    reader.Get("name", text);
    EXPECT_EQ(text, "");
}

TEST(Cdr, TrailingPaddingIsLeftUnread) {
    const Bytes bytes{0, 1, 0, 0, 5, 0, 0, 0};
    CdrReader reader(bytes.data(), bytes.size(), "T");
    std::uint8_t byte = 0;
    reader.Get("byte", byte);
    EXPECT_EQ(byte, 5);
    EXPECT_EQ(reader.offset(), 5u);
    EXPECT_EQ(reader.remaining(), 3u);
}

}  // namespace
}  // namespace dynobs::ros2
