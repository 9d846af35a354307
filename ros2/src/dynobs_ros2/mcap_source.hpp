#pragma once
/// The bytes of an MCAP file for McapReader: a file read piece by piece (pread), or bytes in
/// memory (the fuzz harness, tests). Reads are of ranges the caller has checked against size().
#include <cstdint>
#include <string>

namespace dynobs::ros2 {

class McapSource {
public:
    /// Opens `path` for reading; InputError naming it when it cannot.
    static McapSource File(const std::string& path);
    static McapSource Memory(std::string bytes);
    McapSource(McapSource&& other) noexcept;
    McapSource& operator=(McapSource&& other) noexcept;
    McapSource(const McapSource&) = delete;
    McapSource& operator=(const McapSource&) = delete;
    ~McapSource();

    std::uint64_t size() const { return size_; }
    /// The `n` bytes at `at` (within size()); InputError naming `name` when they cannot be read.
    std::string Read(std::uint64_t at, std::uint64_t n, const std::string& name) const;

private:
    McapSource() = default;
    int fd_{-1};
    std::string bytes_;
    std::uint64_t size_{0};
};

}  // namespace dynobs::ros2
