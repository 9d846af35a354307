#pragma once
/// The compressions of MCAP chunk records: "" (none), "lz4" (an LZ4 frame, liblz4) and "zstd"
/// (a Zstandard frame, libzstd).
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace dynobs::ros2::mcap {

/// True for "", "lz4" and "zstd".
bool KnownCompression(const std::string& compression);
/// `bytes` compressed as `compression` (one of KnownCompression); std::invalid_argument for
/// another.
std::string Compress(const std::string& compression, std::string_view bytes);
/// `bytes` uncompressed, which must come to exactly `uncompressed_size` bytes; FormatError when
/// they do not, the compression is unknown or the data is corrupt. Memory grows with the output
/// actually produced, never with the claimed size alone (a corrupt size costs no allocation).
std::string Decompress(const std::string& compression, std::string_view bytes,
                       std::uint64_t uncompressed_size);

/// Decompress for one chunk after another: keeps its lz4 and zstd contexts, and their
/// buffers, from one to the next (a reader's chunks are alike).
class Decompressor {
public:
    Decompressor();
    ~Decompressor();
    Decompressor(Decompressor&&) noexcept;
    Decompressor& operator=(Decompressor&&) noexcept;
    std::string Decompress(const std::string& compression, std::string_view bytes,
                           std::uint64_t uncompressed_size);

private:
    struct Contexts;
    std::unique_ptr<Contexts> contexts_;
};

}  // namespace dynobs::ros2::mcap
