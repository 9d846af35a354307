#include "dynobs_ros2/mcap_source.hpp"

#include <cerrno>
#include <cstring>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "dynobs/io/errors.hpp"

namespace dynobs::ros2 {

McapSource McapSource::File(const std::string& path) {
    McapSource source;
    source.fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    struct stat st {};
    if (source.fd_ < 0 || ::fstat(source.fd_, &st) != 0)
        throw InputError(path + ": cannot be read: " + std::strerror(errno));
    if (!S_ISREG(st.st_mode)) throw InputError(path + ": not a regular file");
    source.size_ = static_cast<std::uint64_t>(st.st_size);
    return source;
}

McapSource McapSource::Memory(std::string bytes) {
    McapSource source;
    source.size_ = bytes.size();
    source.bytes_ = std::move(bytes);
    return source;
}

McapSource::McapSource(McapSource&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), bytes_(std::move(other.bytes_)), size_(other.size_) {}

McapSource& McapSource::operator=(McapSource&& other) noexcept {
    if (this != &other) {
        if (fd_ >= 0) ::close(fd_);
        fd_ = std::exchange(other.fd_, -1);
        bytes_ = std::move(other.bytes_);
        size_ = other.size_;
    }
    return *this;
}

McapSource::~McapSource() {
    if (fd_ >= 0) ::close(fd_);
}

std::string McapSource::Read(std::uint64_t at, std::uint64_t n, const std::string& name) const {
    if (at > size_ || n > size_ - at)
        throw InputError(name + ": truncated (" + std::to_string(n) + " bytes at byte " +
                         std::to_string(at) + " are past its end, byte " +
                         std::to_string(size_) + ")");
    if (fd_ < 0) return bytes_.substr(static_cast<size_t>(at), static_cast<size_t>(n));
    std::string bytes(static_cast<size_t>(n), '\0');
    for (std::uint64_t done = 0; done < n;) {
        const ssize_t got = ::pread(fd_, bytes.data() + done, static_cast<size_t>(n - done),
                                    static_cast<off_t>(at + done));
        if (got < 0 && errno == EINTR) continue;
        if (got <= 0)
            throw InputError(name + ": cannot be read at byte " + std::to_string(at + done) +
                             (got < 0 ? std::string(": ") + std::strerror(errno)
                                      : std::string(" (the file shrank while read)")));
        done += static_cast<std::uint64_t>(got);
    }
    return bytes;
}

}  // namespace dynobs::ros2
