#pragma once
/// The limits on what the readers take in (docs/dataset-format.md): each file's size, checked
/// before it is parsed (a 50 MB YAML list once took 8 GB), and quoted input, cut in messages (a
/// 20 MB CSV line was once echoed whole). Header-only, for every target that reads files.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "dynobs/io/errors.hpp"

namespace dynobs {

/// YAML files: calib.yaml, --config files, scenarios (the largest real one is a few kB).
inline constexpr std::uintmax_t kMaxYamlBytes = std::uintmax_t{1} << 20;
/// Nodes of a YAML document counted through its aliases: twice what a kMaxYamlBytes file can
/// hold without them, so that only an alias "bomb" (nine levels of ten aliases: 10^9 nodes from
/// 443 bytes) reaches it.
inline constexpr size_t kMaxYamlNodes = size_t{1} << 21;
/// Line-based text of a dataset: poses.txt, times.txt, calib.txt (100 MiB: over a million poses).
inline constexpr std::uintmax_t kMaxTextBytes = std::uintmax_t{100} << 20;
/// Tables that grow with a run: tracks.csv, ground truth, detections, MOT files, PLY clouds.
inline constexpr std::uintmax_t kMaxTableBytes = std::uintmax_t{1} << 30;
/// Quoted input in a message is cut to this many characters (then "…").
inline constexpr size_t kMaxQuotedChars = 80;

/// "52428800 bytes (50.0 MiB)".
inline std::string ByteCount(std::uintmax_t bytes) {
    char mib[32];
    std::snprintf(mib, sizeof(mib), "%.1f", static_cast<double>(bytes) / (1 << 20));
    return std::to_string(bytes) + " bytes (" + mib + " MiB)";
}

/// InputError "name: 52428800 bytes (50.0 MiB) is more than the 1048576 bytes (1.0 MiB) this
/// file may have" when size > max_bytes.
inline void CheckSize(const std::string& name, std::uintmax_t size, std::uintmax_t max_bytes) {
    if (size > max_bytes)
        throw InputError(name + ": " + ByteCount(size) + " is more than the " +
                         ByteCount(max_bytes) + " this file may have");
}

/// CheckSize of a file, before it is read. A missing or unreadable file passes: its reader
/// names that problem.
inline void CheckFileSize(const std::string& path, std::uintmax_t max_bytes) {
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec) CheckSize(path, size, max_bytes);
}

/// read(stream, path) of the file at `path`, after CheckFileSize(path, max_bytes): the one way
/// the stream readers (Read...(istream, name)) get their files. InputError "path: cannot open
/// file (missing or unreadable)" when it cannot be opened.
template <typename Read>
auto ReadCappedFile(const std::string& path, std::uintmax_t max_bytes, Read read,
                    std::ios::openmode mode = std::ios::in) {
    CheckFileSize(path, max_bytes);
    std::ifstream in(path, mode);
    if (!in) throw InputError(path + ": cannot open file (missing or unreadable)");
    return read(in, path);
}

/// `text` as quoted in a message: at most kMaxQuotedChars characters, else cut and ended with
/// "…" (cut at a UTF-8 character boundary).
inline std::string Excerpt(const std::string& text) {
    if (text.size() <= kMaxQuotedChars) return text;
    size_t end = kMaxQuotedChars;
    while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
    return text.substr(0, end) + "\u2026";
}

}  // namespace dynobs
