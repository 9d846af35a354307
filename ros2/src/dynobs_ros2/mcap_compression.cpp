#include "dynobs_ros2/mcap_compression.hpp"

#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "dynobs_ros2/mcap_format.hpp"

namespace dynobs::ros2::mcap {
namespace {

constexpr int kZstdLevel = 3;  // zstd's default: about lz4's speed at a better ratio
/// The largest zstd window accepted: twice the chunk's size, at least 2 MiB (zstd's default
/// level 3 when the compressor is not told the size; told it, as single-shot compression is,
/// the window is no larger than the size), at most 128 MiB. A frame header may declare 128 MiB, which zstd would allocate for any
/// frame, five bytes of content or not.
constexpr int kZstdWindowLogMin = 21, kZstdWindowLogMax = 27;
/// The first output buffer: the claimed size, but no more than 4 times the input or this (a
/// chunk compresses 2 to 5 times); it doubles as the output grows.
constexpr std::uint64_t kFirstOutputBytes = 64 << 10;

/// Output that grows by doubling up to `limit` bytes (one more than expected, so that data
/// larger than its claimed size shows).
class Output {
public:
    Output(std::uint64_t limit, std::uint64_t input_bytes)
        : limit_(limit),
          bytes_(static_cast<size_t>(std::min(limit, std::max(kFirstOutputBytes, 4 * input_bytes))),
                 '\0') {}
    /// Room to write into; grows the buffer when full. False when it may not grow.
    bool Room() {
        if (used_ < bytes_.size()) return true;
        if (bytes_.size() >= limit_) return false;
        bytes_.resize(static_cast<size_t>(std::min<std::uint64_t>(limit_, 2 * bytes_.size())));
        return true;
    }
    char* at() { return bytes_.data() + used_; }
    size_t left() const { return bytes_.size() - used_; }
    void Advance(size_t n) { used_ += n; }
    std::string Take() {
        bytes_.resize(used_);
        return std::move(bytes_);
    }
    size_t used() const { return used_; }

private:
    std::uint64_t limit_;
    std::string bytes_;
    size_t used_{0};
};

std::string DecompressLz4(LZ4F_dctx* dctx, std::string_view in, std::uint64_t size) {
    LZ4F_resetDecompressionContext(dctx);  // after an error, a frame may be half read
    Output out(size + 1, in.size());
    size_t at = 0;
    while (true) {
        if (!out.Room()) throw FormatError("lz4 data larger than its uncompressed size");
        size_t out_n = out.left(), in_n = in.size() - at;
        const size_t hint = LZ4F_decompress(dctx, out.at(), &out_n, in.data() + at, &in_n,
                                            nullptr);
        if (LZ4F_isError(hint))
            throw FormatError(std::string("corrupt lz4 data (") + LZ4F_getErrorName(hint) + ")");
        out.Advance(out_n);
        at += in_n;
        if (hint == 0) break;  // the frame is complete
        if (in_n == 0 && out_n == 0) throw FormatError("the lz4 data ends early");
    }
    if (out.used() != size || at != in.size())
        throw FormatError("lz4 data of " + std::to_string(out.used()) +
                          " bytes uncompressed, not " + std::to_string(size));
    return out.Take();
}

std::string DecompressZstd(ZSTD_DCtx* dctx, std::string_view in, std::uint64_t size) {
    ZSTD_DCtx_reset(dctx, ZSTD_reset_session_only);
    int window_log = kZstdWindowLogMin;
    while (window_log < kZstdWindowLogMax && (std::uint64_t{1} << window_log) < 2 * size)
        ++window_log;
    ZSTD_DCtx_setParameter(dctx, ZSTD_d_windowLogMax, window_log);
    Output out(size + 1, in.size());
    ZSTD_inBuffer input{in.data(), in.size(), 0};
    while (true) {
        if (!out.Room()) throw FormatError("zstd data larger than its uncompressed size");
        ZSTD_outBuffer output{out.at(), out.left(), 0};
        const size_t hint = ZSTD_decompressStream(dctx, &output, &input);
        if (ZSTD_isError(hint))
            throw FormatError(std::string("corrupt zstd data (") + ZSTD_getErrorName(hint) + ")");
        out.Advance(output.pos);
        if (hint == 0 && input.pos == input.size) break;  // the last frame is complete
        if (input.pos == input.size && output.pos < output.size)
            throw FormatError("the zstd data ends early");
    }
    if (out.used() != size)
        throw FormatError("zstd data of " + std::to_string(out.used()) +
                          " bytes uncompressed, not " + std::to_string(size));
    return out.Take();
}

}  // namespace

bool KnownCompression(const std::string& compression) {
    return compression.empty() || compression == "lz4" || compression == "zstd";
}

std::string Compress(const std::string& compression, std::string_view bytes) {
    if (compression.empty()) return std::string(bytes);
    std::string out;
    if (compression == "lz4") {
        LZ4F_preferences_t prefs{};
        prefs.frameInfo.contentSize = bytes.size();
        out.resize(LZ4F_compressFrameBound(bytes.size(), &prefs));
        const size_t n =
            LZ4F_compressFrame(out.data(), out.size(), bytes.data(), bytes.size(), &prefs);
        if (LZ4F_isError(n)) throw std::runtime_error(LZ4F_getErrorName(n));
        out.resize(n);
    } else if (compression == "zstd") {
        out.resize(ZSTD_compressBound(bytes.size()));
        const size_t n =
            ZSTD_compress(out.data(), out.size(), bytes.data(), bytes.size(), kZstdLevel);
        if (ZSTD_isError(n)) throw std::runtime_error(ZSTD_getErrorName(n));
        out.resize(n);
    } else {
        throw std::invalid_argument("unknown MCAP compression '" + compression + "'");
    }
    return out;
}

struct Decompressor::Contexts {
    LZ4F_dctx* lz4{nullptr};
    ZSTD_DCtx* zstd{nullptr};
    ~Contexts() {
        if (lz4) LZ4F_freeDecompressionContext(lz4);
        ZSTD_freeDCtx(zstd);
    }
};

Decompressor::Decompressor() : contexts_(std::make_unique<Contexts>()) {}
Decompressor::~Decompressor() = default;
Decompressor::Decompressor(Decompressor&&) noexcept = default;
Decompressor& Decompressor::operator=(Decompressor&&) noexcept = default;

std::string Decompress(const std::string& compression, std::string_view bytes,
                       std::uint64_t uncompressed_size) {
    return Decompressor().Decompress(compression, bytes, uncompressed_size);
}

std::string Decompressor::Decompress(const std::string& compression, std::string_view bytes,
                                     std::uint64_t uncompressed_size) {
    if (compression.empty()) {
        if (bytes.size() != uncompressed_size)
            throw FormatError("uncompressed records of " + std::to_string(bytes.size()) +
                              " bytes, not " + std::to_string(uncompressed_size));
        return std::string(bytes);
    }
    if (uncompressed_size > (std::uint64_t{1} << 62))
        throw FormatError("an uncompressed size of " + std::to_string(uncompressed_size) + " bytes");
    if (compression == "lz4") {
        if (!contexts_->lz4 &&
            LZ4F_isError(LZ4F_createDecompressionContext(&contexts_->lz4, LZ4F_VERSION)))
            throw std::bad_alloc();
        return DecompressLz4(contexts_->lz4, bytes, uncompressed_size);
    }
    if (compression == "zstd") {
        if (!contexts_->zstd && !(contexts_->zstd = ZSTD_createDCtx())) throw std::bad_alloc();
        return DecompressZstd(contexts_->zstd, bytes, uncompressed_size);
    }
    throw FormatError("unknown compression '" + compression + "'");
}

}  // namespace dynobs::ros2::mcap
