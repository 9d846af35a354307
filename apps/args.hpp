#pragma once
/// A small command-line parser: positional arguments, `--key value` options and `--switch`es,
/// by each command's one CommandSpec (which also gives its --help). Unknown options are errors,
/// so a typo never runs with defaults silently.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynobs/io/input_limits.hpp"

namespace dynobs::cli {

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct Args {
    std::vector<std::string> positional;
    std::map<std::string, std::string> options;
    std::set<std::string> switches;

    bool Has(const std::string& name) const { return switches.count(name) > 0; }
    /// UsageError "expects WHAT; got 2 arguments: 'a' 'b'" unless there are `count` positional
    /// arguments (each quoted, cut to kMaxQuotedChars).
    void RequirePositional(size_t count, const std::string& what) const {
        if (positional.size() == count) return;
        std::string got = "; got " + std::to_string(positional.size()) +
                          (positional.size() == 1 ? " argument" : " arguments");
        for (size_t i = 0; i < positional.size(); ++i)
            got += (i ? " '" : ": '") + Excerpt(positional[i]) + "'";
        throw UsageError("expects " + what + got);
    }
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

/// UsageError "--FLAG: ERROR" unless `error` is empty: `error` is the Validate() message of the
/// config the flag `flag` just changed, told as the flag the user typed.
inline void RequireValidFlag(const std::string& flag, const std::string& error) {
    if (!error.empty()) throw UsageError("--" + flag + ": " + error);
}

/// `field` of `config` set to the number of --flag (kept when absent), then RequireValidFlag
/// with Validate(config): a flag that overrides one config field.
template <typename Config>
void OverrideFromFlag(const Args& args, const std::string& flag, Config& config, double& field) {
    field = args.GetDouble(flag, field);
    RequireValidFlag(flag, Validate(config));
}

/// One option of a command: `--name VALUE` (value_name set) or a `--switch` (value_name empty).
struct OptionSpec {
    std::string name;        ///< as typed, without the dashes
    /// "N", "FILE", ...; empty for a switch; in brackets ("[PORT]") a value that may be left
    /// out: the next argument is taken only when it is a whole number, else it is a switch.
    std::string value_name;
    std::string help;        ///< what it does, with its default
};

/// A command's usage: the one list of its options, read by both Parse and HelpText.
struct CommandSpec {
    std::string name;      ///< "run"
    std::string operands;  ///< "DATASET"; empty when it takes none
    std::string summary;   ///< what it does, one or two lines
    std::vector<OptionSpec> options;
};

/// `--help` or `-h` was given: what() is the command's help text (print it, exit 0).
struct HelpRequest : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// "dynobs run DATASET [options]".
inline std::string Synopsis(const CommandSpec& c) {
    return "dynobs " + c.name + (c.operands.empty() ? "" : " " + c.operands) +
           (c.options.empty() ? "" : " [options]");
}

/// Usage, summary, and each option with its value and default.
inline std::string HelpText(const CommandSpec& c) {
    std::string text = "usage: " + Synopsis(c) + "\n\n" + c.summary + "\n\noptions:\n";
    std::vector<OptionSpec> options = c.options;
    options.push_back({"help", "", "print this help and exit (also -h)"});
    for (const OptionSpec& o : options) {
        std::string flag = "  --" + o.name + (o.value_name.empty() ? "" : " " + o.value_name);
        flag.resize(std::max<size_t>(flag.size() + 2, 26), ' ');
        text += flag + o.help + "\n";
    }
    return text;
}

/// Parses argv[first..] by the options of `spec`; HelpRequest on --help or -h.
inline Args Parse(int argc, char** argv, int first, const CommandSpec& spec) {
    Args a;
    for (int i = first; i < argc; ++i) {
        const std::string s = argv[i];
        if (s == "--help" || s == "-h") throw HelpRequest(HelpText(spec));
        if (s.rfind("--", 0) != 0 || s.size() == 2) {
            a.positional.push_back(s);
            continue;
        }
        const std::string name = s.substr(2);
        const auto option = std::find_if(spec.options.begin(), spec.options.end(),
                                         [&](const OptionSpec& o) { return o.name == name; });
        if (option == spec.options.end())
            throw UsageError("unknown option --" + name + " (dynobs " + spec.name +
                             " --help lists the options)");
        const bool optional = option->value_name.rfind("[", 0) == 0;
        const auto is_number = [](const std::string& v) {
            return !v.empty() && std::all_of(v.begin(), v.end(),
                                             [](char c) { return c >= '0' && c <= '9'; });
        };
        if (option->value_name.empty() || (optional && !(i + 1 < argc && is_number(argv[i + 1])))) {
            a.switches.insert(name);
        } else {
            if (i + 1 >= argc) throw UsageError("--" + name + " needs a value");
            a.options[name] = argv[++i];
        }
    }
    return a;
}

}  // namespace dynobs::cli
