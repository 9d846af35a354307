#pragma once
/// ROS 2's message encoding: OMG CDR version 1 (XCDR1, "plain CDR") as rmw_fastrtps and
/// rmw_cyclonedds write it and rosbag2 stores it. A 4-byte encapsulation header (0x00 0x01 =
/// little endian, 0x00 0x00 = big endian, then two option bytes), then the fields in order, each
/// primitive aligned to its own size (8 for 64-bit values) counted from the byte after the
/// header. Strings are a uint32 length that includes the terminating NUL, the bytes and the NUL;
/// sequences a uint32 count and the elements; fixed arrays the elements alone; bool one byte.
///
/// The reader trusts no length: every count and every read is checked against the bytes left,
/// and a failure is an InputError that names the message type and the field being read, e.g.
/// "CDR: sensor_msgs/msg/Image.data: a sequence of 4294967295 bytes in a message of 120 bytes".
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "dynobs/io/errors.hpp"

namespace dynobs::ros2 {

enum class CdrEndian { kLittle, kBig };

/// Appends the fields of one message to a CDR buffer that starts with its encapsulation header.
class CdrWriter {
public:
    explicit CdrWriter(CdrEndian endian = CdrEndian::kLittle);

    template <typename T>
    void Put(T value) {
        static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>);
        PutRaw(&value, sizeof(T), 1);
    }
    void Put(bool value);
    void Put(const std::string& value);
    /// A sequence's count; std::length_error above 2^32 - 1 elements.
    void PutLength(std::size_t count);
    template <typename T>
    void PutSequence(const std::vector<T>& values) {
        PutLength(values.size());
        PutRaw(values.data(), sizeof(T), values.size());
    }
    template <typename T, std::size_t N>
    void PutArray(const std::array<T, N>& values) {
        PutRaw(values.data(), sizeof(T), N);
    }

    /// The message, header included; the writer is empty afterwards.
    std::vector<std::uint8_t> Take();

private:
    /// `count` elements of `size` bytes each, aligned to `size`, byte-swapped for big endian.
    void PutRaw(const void* data, std::size_t size, std::size_t count);

    std::vector<std::uint8_t> buffer_;
    bool swap_{false};
};

/// Reads the fields of one CDR message in order; see the file comment for the checks.
class CdrReader {
public:
    /// Reads the encapsulation header; InputError if it is missing or not plain CDR.
    CdrReader(const std::uint8_t* data, std::size_t size, std::string type_name);

    template <typename T>
    void Get(const char* field, T& value) {
        static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>);
        GetRaw(field, &value, sizeof(T), 1);
    }
    void Get(const char* field, bool& value);
    void Get(const char* field, std::string& value);
    /// A sequence's count, checked: `count * min_element_bytes` must fit in the bytes left
    /// (0: a sequence of nested messages, each at least one byte).
    std::size_t GetLength(const char* field, std::size_t min_element_bytes);
    template <typename T>
    void GetSequence(const char* field, std::vector<T>& values) {
        values.resize(GetLength(field, sizeof(T)));
        GetRaw(field, values.data(), sizeof(T), values.size());
    }
    template <typename T, std::size_t N>
    void GetArray(const char* field, std::array<T, N>& values) {
        GetRaw(field, values.data(), sizeof(T), N);
    }

    /// Enters a nested message field (index >= 0: an element of a sequence), for error messages.
    void Enter(const char* field, std::int64_t index = -1);
    void Leave();

    /// Throws InputError "CDR: <type>.<path>.<field>: <what>".
    [[noreturn]] void Fail(const char* field, const std::string& what) const;

    CdrEndian endian() const { return swap_ != kHostIsBig ? CdrEndian::kBig : CdrEndian::kLittle; }
    std::size_t offset() const { return offset_; }  ///< bytes read, header included
    std::size_t remaining() const { return size_ - offset_; }

private:
    static constexpr bool kHostIsBig = __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;
    struct PathPart {
        const char* field;
        std::int64_t index;
    };
    void GetRaw(const char* field, void* out, std::size_t size, std::size_t count);
    void Align(const char* field, std::size_t alignment);

    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t offset_{0};
    bool swap_{false};
    std::string type_name_;
    std::vector<PathPart> path_;
};

/// Reads a nested message field: `Read(reader, value)` inside Enter/Leave.
template <typename T>
void ReadField(CdrReader& reader, const char* field, T& value) {
    reader.Enter(field);
    Read(reader, value);
    reader.Leave();
}

/// Reads a sequence of nested messages; memory grows with the bytes read, not the claimed count.
template <typename T>
void ReadSequence(CdrReader& reader, const char* field, std::vector<T>& values) {
    const std::size_t count = reader.GetLength(field, 0);
    values.clear();
    values.reserve(count < 1024 ? count : 1024);
    for (std::size_t i = 0; i < count; ++i) {
        reader.Enter(field, static_cast<std::int64_t>(i));
        Read(reader, values.emplace_back());
        reader.Leave();
    }
}

template <typename T>
void WriteSequence(CdrWriter& writer, const std::vector<T>& values) {
    writer.PutLength(values.size());
    for (const T& value : values) Write(writer, value);
}

}  // namespace dynobs::ros2
