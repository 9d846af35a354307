#pragma once
/// The resident memory of this process, for the long-run memory check (docs/RELIABILITY.md).
#include <optional>
#include <string>

namespace dynobs {

struct ProcessMemory {
    long long rss_kb{0};       ///< VmRSS: resident now [kB]
    long long peak_rss_kb{0};  ///< VmHWM: the highest resident size so far [kB]
};

/// VmRSS and VmHWM from the text of a /proc/PID/status file; nullopt when either is missing.
std::optional<ProcessMemory> ParseProcStatus(const std::string& status_text);

/// This process's memory from /proc/self/status; nullopt where there is none (not Linux).
std::optional<ProcessMemory> ReadProcessMemory();

}  // namespace dynobs
