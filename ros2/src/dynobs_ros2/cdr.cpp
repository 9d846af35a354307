#include "dynobs_ros2/cdr.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace dynobs::ros2 {
namespace {

constexpr std::size_t kHeaderBytes = 4;
constexpr bool kHostIsBig = __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;

/// Alignment of a primitive in XCDR1: its own size (1, 2, 4 or 8 bytes).
std::size_t Padding(std::size_t offset_after_header, std::size_t alignment) {
    return (alignment - offset_after_header % alignment) % alignment;
}

void SwapEach(std::uint8_t* bytes, std::size_t size, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) std::reverse(bytes + i * size, bytes + (i + 1) * size);
}

}  // namespace

CdrWriter::CdrWriter(CdrEndian endian)
    : buffer_{0x00, endian == CdrEndian::kLittle ? std::uint8_t{0x01} : std::uint8_t{0x00}, 0x00,
              0x00},
      swap_{(endian == CdrEndian::kBig) != kHostIsBig} {}

void CdrWriter::PutRaw(const void* data, std::size_t size, std::size_t count) {
    if (count == 0) return;  // an empty sequence adds no padding after its count
    buffer_.resize(buffer_.size() + Padding(buffer_.size() - kHeaderBytes, size), 0);
    const std::size_t start = buffer_.size();
    buffer_.resize(start + size * count);
    std::memcpy(buffer_.data() + start, data, size * count);
    if (swap_ && size > 1) SwapEach(buffer_.data() + start, size, count);
}

void CdrWriter::Put(bool value) { Put(static_cast<std::uint8_t>(value ? 1 : 0)); }

void CdrWriter::Put(const std::string& value) {
    PutLength(value.size() + 1);
    PutRaw(value.c_str(), 1, value.size() + 1);  // c_str() ends with the NUL
}

void CdrWriter::PutLength(std::size_t count) {
    if (count > std::numeric_limits<std::uint32_t>::max()) {
        throw std::length_error("CDR: a sequence of " + std::to_string(count) +
                                " elements does not fit a uint32 count");
    }
    Put(static_cast<std::uint32_t>(count));
}

std::vector<std::uint8_t> CdrWriter::Take() {
    std::vector<std::uint8_t> out = std::move(buffer_);
    buffer_.clear();
    return out;
}

CdrReader::CdrReader(const std::uint8_t* data, std::size_t size, std::string type_name)
    : data_{data}, size_{size}, type_name_{std::move(type_name)} {
    if (size_ < kHeaderBytes) {
        Fail(nullptr,
             "a message of " + std::to_string(size_) + " bytes has no 4-byte encapsulation header");
    }
    if (data_[0] != 0x00 || data_[1] > 0x01) {
        Fail(nullptr, "encapsulation " + std::to_string(data_[0]) + " " + std::to_string(data_[1]) +
                          " is not plain CDR (0 0: big endian, 0 1: little endian)");
    }
    swap_ = (data_[1] == 0x00) != kHostIsBig;  // bytes 2 and 3 are options, unused in XCDR1
    offset_ = kHeaderBytes;
}

void CdrReader::Align(const char* field, std::size_t alignment) {
    const std::size_t padding = Padding(offset_ - kHeaderBytes, alignment);
    if (padding > remaining()) {
        Fail(field, "the message ends (" + std::to_string(size_) + " bytes) in its padding");
    }
    offset_ += padding;
}

void CdrReader::GetRaw(const char* field, void* out, std::size_t size, std::size_t count) {
    if (count == 0) return;
    Align(field, size);
    if (count > remaining() / size) {
        Fail(field, "needs " + std::to_string(size * count) + " bytes at offset " +
                        std::to_string(offset_) + ", the message ends at " + std::to_string(size_));
    }
    std::memcpy(out, data_ + offset_, size * count);
    if (swap_ && size > 1) SwapEach(static_cast<std::uint8_t*>(out), size, count);
    offset_ += size * count;
}

void CdrReader::Get(const char* field, bool& value) {
    std::uint8_t byte = 0;
    Get(field, byte);
    value = byte != 0;
}

void CdrReader::Get(const char* field, std::string& value) {
    const std::size_t length = GetLength(field, 1);
    if (length == 0) {  // not written by Fast CDR or Cyclone (they write 1 and a NUL): tolerated
        value.clear();
        return;
    }
    if (data_[offset_ + length - 1] != 0) Fail(field, "a string without its terminating NUL");
    value.assign(reinterpret_cast<const char*>(data_ + offset_), length - 1);
    offset_ += length;
}

std::size_t CdrReader::GetLength(const char* field, std::size_t min_element_bytes) {
    std::uint32_t count = 0;
    Get(field, count);
    if (count > remaining() / std::max<std::size_t>(min_element_bytes, 1)) {
        std::string what = "a sequence of " + std::to_string(count);
        if (min_element_bytes == 0) {
            what += " messages";
        } else if (min_element_bytes == 1) {
            what += " bytes";
        } else {
            what += " elements of " + std::to_string(min_element_bytes) + " bytes";
        }
        Fail(field, what + " in a message of " + std::to_string(size_) + " bytes (" +
                        std::to_string(remaining()) + " left)");
    }
    return count;
}

void CdrReader::Enter(const char* field, std::int64_t index) { path_.push_back({field, index}); }

void CdrReader::Leave() { path_.pop_back(); }

void CdrReader::Fail(const char* field, const std::string& what) const {
    std::string where = "CDR: " + type_name_;
    for (const PathPart& part : path_) {
        where += std::string(".") + part.field;
        if (part.index >= 0) where += "[" + std::to_string(part.index) + "]";
    }
    if (field != nullptr) where += std::string(".") + field;
    throw InputError(where + ": " + what);
}

}  // namespace dynobs::ros2
