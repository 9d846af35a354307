#pragma once
/// The library's error for a config that fails its Validate(): constructors that take a config
/// check it in every build type (an assert would vanish in Release) and throw this.
#include <stdexcept>
#include <string>

namespace dynobs {

/// A bad config value; what() is "section.field ...: the accepted range", as Validate says it.
class ConfigError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

/// Throws ConfigError("section.message") (or "message" for an empty section) unless `message`,
/// a Validate() result, is empty.
inline void ThrowIfInvalid(const std::string& section, const std::string& message) {
    if (!message.empty()) throw ConfigError(section.empty() ? message : section + "." + message);
}

}  // namespace dynobs
