#include "dynobs/io/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/writers.hpp"

namespace dynobs {
namespace {

namespace fs = std::filesystem;

/// True when `dir` holds nothing but, perhaps, a lock file (a claim that died before marking).
bool EmptyButForLock(const fs::path& dir) {
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
        if (e.path().filename() != OutputFolder::kLock) return false;
    return true;
}

/// Local time as YYYYMMDD-HHMMSS.
std::string Timestamp() {
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    char text[32];
    std::strftime(text, sizeof text, "%Y%m%d-%H%M%S", &local);
    return text;
}

/// Renames the folder or file `dir` to DIR.old-<timestamp> (with -2, -3 ... when taken);
/// returns the new name.
std::string MoveAside(const fs::path& dir, const char* what = "folder") {
    const fs::path from = fs::weakly_canonical(dir);
    const std::string stem = from.string() + ".old-" + Timestamp();
    fs::path to = stem;
    for (int k = 2; fs::exists(fs::symlink_status(to)); ++k) to = stem + "-" + std::to_string(k);
    std::error_code ec;
    fs::rename(from, to, ec);
    if (ec)
        throw InputError(dir.string() + ": cannot move the " + what + " aside to " + to.string() +
                         " (--force): " + ec.message());
    return to.string();
}

/// An flock on DIR/.dynobs.lock, or InputError when another process holds it.
int LockFolder(const fs::path& dir) {
    const std::string lock = (dir / OutputFolder::kLock).string();
    const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
        throw InputError(
            lock + ": cannot create the lock file of the output folder: " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const int error = errno;
        ::close(fd);
        if (error == EWOULDBLOCK)
            throw InputError(dir.string() + ": another dynobs run holds this output folder (lock " +
                             lock + "); wait for it to end or choose another output folder");
        throw InputError(lock + ": cannot lock the output folder: " + std::strerror(error));
    }
    return fd;
}

}  // namespace

std::string ClaimOutputFile(const std::string& path, bool force) {
    std::error_code ec;
    const fs::file_status status = fs::symlink_status(path, ec);
    if (!fs::exists(status)) return "";
    if (fs::is_directory(status))
        throw InputError(path + ": is a folder; the output is a file: choose another name");
    if (!force)
        throw InputError(path + ": exists; dynobs never overwrites a file it cannot tell it wrote: "
                                "choose a new name, or pass --force to move this one aside to " +
                         path + ".old-<timestamp>");
    return MoveAside(path, "file");
}

bool IsDynobsOutput(const std::string& dir) {
    std::error_code ec;
    return fs::is_regular_file(fs::path(dir) / OutputFolder::kMarker, ec);
}

OutputFolder::OutputFolder(const std::string& dir, const OutputFolderOptions& options)
    : path_(dir) {
    std::error_code ec;
    const fs::file_status status = fs::status(dir, ec);
    if (fs::exists(status) && !fs::is_directory(status))
        throw InputError(dir + ": exists and is not a folder; choose another output folder");
    if (fs::is_directory(status) && !IsDynobsOutput(dir) && !EmptyButForLock(dir)) {
        if (!options.force)
            throw InputError(dir + ": not empty and not an output folder of dynobs (no " + kMarker +
                             " file in it); dynobs never deletes or overwrites what it did not "
                             "write: choose a new or empty folder, or pass --force to move this "
                             "one aside to " +
                             dir + ".old-<timestamp>");
        moved_aside_to_ = MoveAside(dir);
    }
    fs::create_directories(dir, ec);
    if (ec) throw InputError(dir + ": cannot create the output folder: " + ec.message());
    lock_fd_ = LockFolder(dir);
    try {
        Remove(options.replaces);  // under the lock, and only in a folder of ours
        WriteFile((fs::path(dir) / kMarker).string(),
                  "written by " + options.writer +
                      "; dynobs may overwrite or remove what is in this folder\n");
    } catch (...) {
        ::close(lock_fd_);
        throw;
    }
}

void ReportMovedAside(const OutputFolder& folder, const char* who) {
    if (!folder.moved_aside_to().empty())
        std::fprintf(stderr, "%s: %s was not an output folder of dynobs: moved aside to %s\n", who,
                     folder.path().c_str(), folder.moved_aside_to().c_str());
}

OutputFolder::~OutputFolder() {
    if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the flock
}

void OutputFolder::Remove(const std::vector<std::string>& names) const {
    for (const std::string& name : names) {
        const fs::path entry = fs::path(path_) / name;
        std::error_code ec;
        fs::remove_all(entry, ec);  // a missing entry is no error
        if (ec) throw InputError(entry.string() + ": cannot remove the earlier output: " + ec.message());
    }
}

}  // namespace dynobs
