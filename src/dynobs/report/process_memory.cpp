#include "dynobs/report/process_memory.hpp"

#include <fstream>
#include <sstream>

namespace dynobs {

std::optional<ProcessMemory> ParseProcStatus(const std::string& status_text) {
    std::istringstream lines(status_text);
    std::optional<long long> rss, peak;
    for (std::string line; std::getline(lines, line);) {
        std::istringstream fields(line);
        std::string key;
        long long kb = 0;
        if (!(fields >> key >> kb)) continue;
        if (key == "VmRSS:") rss = kb;
        if (key == "VmHWM:") peak = kb;
    }
    if (!rss || !peak) return std::nullopt;
    return ProcessMemory{*rss, *peak};
}

std::optional<ProcessMemory> ReadProcessMemory() {
    std::ifstream in("/proc/self/status");
    if (!in) return std::nullopt;
    std::ostringstream text;
    text << in.rdbuf();
    return ParseProcStatus(text.str());
}

}  // namespace dynobs
