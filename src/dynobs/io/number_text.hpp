#pragma once
/// Numbers as text for the io layer's writers: the shortest text that reads back as the same
/// double, and its JSON form (header-only).
#include <charconv>
#include <cmath>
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

}  // namespace dynobs
