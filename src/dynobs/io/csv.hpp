#pragma once
/// The one line splitter of the io readers (CSV, key: value files).
#include <string>
#include <vector>

namespace dynobs {

/// The `separator`-separated fields of a line, each without surrounding blanks (and '\r'). An
/// empty line is one empty field; a trailing separator adds an empty last field.
inline std::vector<std::string> SplitFields(const std::string& line, char separator = ',') {
    std::vector<std::string> fields;
    size_t start = 0;
    for (;;) {
        const size_t end = line.find(separator, start);
        const std::string raw = line.substr(start, end == std::string::npos ? end : end - start);
        const size_t first = raw.find_first_not_of(" \t\r");
        const size_t last = raw.find_last_not_of(" \t\r");
        fields.push_back(first == std::string::npos ? "" : raw.substr(first, last - first + 1));
        if (end == std::string::npos) return fields;
        start = end + 1;
    }
}

}  // namespace dynobs
