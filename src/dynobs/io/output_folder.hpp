#pragma once
/// The folders dynobs writes its outputs into (issue 12: a program never deletes what it did not
/// create). Every output folder holds the marker file `.dynobs`, naming what wrote it; only an
/// empty folder or one with the marker is written into, and only the writer's own entries are
/// removed from it. A non-empty folder without the
/// marker is refused, or, with `force`, moved aside to NAME.old-<timestamp>: never deleted.
/// While held, the folder is locked (flock on NAME/.dynobs.lock), so that a second run into it
/// stops with an error instead of both writing the same files.
#include <string>
#include <vector>

namespace dynobs {

struct OutputFolderOptions {
    std::string writer{"dynobs"};  ///< what writes the folder, kept in the marker ("dynobs run")
    bool force{false};  ///< move a non-empty folder without the marker aside instead of refusing
    /// The entries (files or folders) of an earlier output of this writer, removed when the
    /// folder is claimed: only these, whatever else a user put into the folder stays.
    std::vector<std::string> replaces{};
};

/// An output folder this process holds, created when missing, marked and locked until the
/// object is destroyed (or the process ends, however it ends).
class OutputFolder {
public:
    static constexpr const char* kMarker = ".dynobs";
    static constexpr const char* kLock = ".dynobs.lock";

    /// Claims `dir`; throws InputError naming the folder when it is not ours (and not `force`),
    /// another process holds it, or it cannot be created.
    OutputFolder(const std::string& dir, const OutputFolderOptions& options);
    ~OutputFolder();
    OutputFolder(const OutputFolder&) = delete;
    OutputFolder& operator=(const OutputFolder&) = delete;

    const std::string& path() const { return path_; }
    /// Where `force` moved a foreign folder to; empty when nothing was moved.
    const std::string& moved_aside_to() const { return moved_aside_to_; }
    /// Removes the entries `names` of the folder where they exist (it is ours: we hold it).
    void Remove(const std::vector<std::string>& names) const;

private:
    std::string path_;
    std::string moved_aside_to_;
    int lock_fd_{-1};
};

/// Claims `path` for a single output file (`dynobs detect --out`): a file holds no marker, so an
/// existing one is refused (InputError naming it), or with `force` moved aside to
/// PATH.old-<timestamp>, and never overwritten. Returns where it was moved; empty when nothing was.
std::string ClaimOutputFile(const std::string& path, bool force);

/// True when `dir` is a folder with the marker of an earlier dynobs output.
bool IsDynobsOutput(const std::string& dir);

/// Tells on stderr, after `who` ("dynobs run"), where `force` moved a foreign folder; nothing
/// when nothing was moved.
void ReportMovedAside(const OutputFolder& folder, const char* who);

}  // namespace dynobs
