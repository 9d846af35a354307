#pragma once
/// Numbers as text for the io layer's writers: the shortest text that reads back as the same
/// double, and its JSON form; and a JSON string (header-only).
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

namespace dynobs {

/// Shortest text that reads back as exactly `value` (std::to_chars), e.g. "0.1", "3", "1e-07".
inline std::string ShortestText(double value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    return std::string(buffer, result.ptr);
}

/// A JSON number, or null for an undefined (nullopt) or non-finite value.
inline std::string JsonNumber(std::optional<double> value) {
    return value && std::isfinite(*value) ? ShortestText(*value) : "null";
}

/// `text` as a JSON string: in quotes, with quotes, backslashes and control characters escaped
/// (other bytes as they are: UTF-8 passes through).
inline std::string JsonString(const std::string& text) {
    std::string out = "\"";
    for (const char c : text) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char code[8];
            std::snprintf(code, sizeof code, "\\u%04x", c);
            out += code;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

}  // namespace dynobs
