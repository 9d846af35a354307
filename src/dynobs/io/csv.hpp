#pragma once
/// The one line splitter and field parsers of the io readers (CSV, key: value files).
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/input_limits.hpp"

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

/// A finite number; InputError "WHERE: field 'FIELD' is not a number / not finite: 'TOKEN'".
inline double ParseNumberField(const std::string& token, const std::string& where,
                               const std::string& field) {
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    if (token.empty() || end != token.c_str() + token.size() || errno == ERANGE)
        throw InputError(where + ": field '" + field + "' is not a number: '" + Excerpt(token) +
                         "'");
    if (!std::isfinite(value))
        throw InputError(where + ": field '" + field + "' is not finite: '" + Excerpt(token) + "'");
    return value;
}

/// An integer written as one ("1.0" is not); InputError naming where, the field and the token.
inline int ParseIntField(const std::string& token, const std::string& where,
                         const std::string& field) {
    int value = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (token.empty() || ec != std::errc() || end != token.data() + token.size())
        throw InputError(where + ": field '" + field + "' is not an integer: '" + Excerpt(token) +
                         "'");
    return value;
}

}  // namespace dynobs
