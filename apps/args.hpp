#pragma once
/// A small command-line parser: positional arguments, `--key value` options and `--switch`es.
/// Unknown options are errors, so a typo never runs with defaults silently.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace dynobs::cli {

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct Args {
    std::vector<std::string> positional;
    std::map<std::string, std::string> options;
    std::set<std::string> switches;

    bool Has(const std::string& name) const { return switches.count(name) > 0; }
    std::string Get(const std::string& name, const std::string& fallback) const {
        const auto it = options.find(name);
        return it == options.end() ? fallback : it->second;
    }
    /// The option as an integer >= minimum, or fallback when absent.
    int GetInt(const std::string& name, int fallback, int minimum) const {
        const auto it = options.find(name);
        if (it == options.end()) return fallback;
        size_t used = 0;
        int v = 0;
        try {
            v = std::stoi(it->second, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != it->second.size() || v < minimum)
            throw UsageError("--" + name + " expects an integer >= " + std::to_string(minimum) +
                             ", got '" + it->second + "'");
        return v;
    }
    /// The option as a finite number, or fallback when absent.
    double GetDouble(const std::string& name, double fallback) const {
        const auto it = options.find(name);
        if (it == options.end()) return fallback;
        errno = 0;
        char* end = nullptr;
        const double value = std::strtod(it->second.c_str(), &end);
        if (it->second.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(value))
            throw UsageError("--" + name + " expects a number, got '" + it->second + "'");
        return value;
    }
};

/// Parses argv[first..]; `valued` names options that take a value, `flags` those that do not.
inline Args Parse(int argc, char** argv, int first, const std::set<std::string>& valued,
                  const std::set<std::string>& flags) {
    Args a;
    for (int i = first; i < argc; ++i) {
        const std::string s = argv[i];
        if (s.rfind("--", 0) != 0 || s.size() == 2) {
            a.positional.push_back(s);
            continue;
        }
        const std::string name = s.substr(2);
        if (flags.count(name)) {
            a.switches.insert(name);
        } else if (valued.count(name)) {
            if (i + 1 >= argc) throw UsageError("--" + name + " needs a value");
            a.options[name] = argv[++i];
        } else {
            throw UsageError("unknown option --" + name);
        }
    }
    return a;
}

}  // namespace dynobs::cli
