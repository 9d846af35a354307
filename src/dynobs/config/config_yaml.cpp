#include "dynobs/config/config_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/input_limits.hpp"
#include "dynobs/io/number_text.hpp"
#include "dynobs/io/yaml_file.hpp"

namespace dynobs {
namespace {

/// A string as a double-quoted YAML scalar (backslash and quote escaped).
std::string QuoteYaml(const std::string& text) {
    std::string out = "\"";
    for (const char ch : text) {
        if (ch == '"' || ch == '\\') out += '\\';
        out += ch;
    }
    return out + "\"";
}

/// Shortest text that parses back to exactly `v` (std::to_chars), with ".0" so it reads as a
/// double; infinities in YAML's spelling (.inf, -.inf), which ParseDouble reads back.
std::string FormatDouble(double v) {
    if (std::isinf(v)) return v > 0.0 ? ".inf" : "-.inf";
    if (std::isnan(v)) return ".nan";  // never loads: no parameter is meaningfully NaN
    std::string text = ShortestText(v);
    if (text.find_first_of(".e") == std::string::npos) text += ".0";
    return text;
}

std::optional<int> ParseInt(const std::string& text) {
    const char* begin = text.data() + (text.size() > 1 && text[0] == '+' ? 1 : 0);
    const char* end = text.data() + text.size();
    int value = 0;
    const auto result = std::from_chars(begin, end, value);
    if (result.ec != std::errc() || result.ptr != end) return std::nullopt;
    return value;
}

/// Decimal numbers and YAML's infinities (.inf, -.inf: e.g. no raytrace range limit); no hex,
/// no NaN and no overflow to infinity. Validate then judges the value.
std::optional<double> ParseDouble(const std::string& text) {
    for (const char* inf : {".inf", ".Inf", ".INF"}) {
        if (text == inf || text == std::string("+") + inf)
            return std::numeric_limits<double>::infinity();
        if (text == std::string("-") + inf) return -std::numeric_limits<double>::infinity();
    }
    const char* begin = text.data() + (text.size() > 1 && text[0] == '+' ? 1 : 0);
    const char* end = text.data() + text.size();
    double value = 0.0;
    const auto result = std::from_chars(begin, end, value, std::chars_format::general);
    if (result.ec != std::errc() || result.ptr != end || !std::isfinite(value)) return std::nullopt;
    return value;
}

size_t EditDistance(const std::string& a, const std::string& b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diagonal = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            const size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = up;
        }
    }
    return row[b.size()];
}

std::string Leaf(const std::string& path) { return path.substr(path.rfind('.') + 1); }

/// Every section path ("motion", "motion.kalman") and key path, in table order.
std::vector<std::string> KnownPaths() {
    std::vector<std::string> paths;
    for (const ConfigKey& key : ConfigKeys()) {
        const std::string section = key.section;
        for (size_t dot = 0; dot != std::string::npos && !section.empty();) {
            dot = section.find('.', dot + 1);
            const std::string prefix = section.substr(0, dot);
            if (std::find(paths.begin(), paths.end(), prefix) == paths.end())
                paths.push_back(prefix);
        }
        paths.push_back(key.Path());
    }
    return paths;
}

/// The known path closest to `path`; a key under the wrong section matches by its last part.
/// Only the first kMaxQuotedChars characters count: no known path is near that long, and the
/// edit distance of a 1 MB key to every known path took 40 s.
std::string ClosestPath(const std::string& full_path) {
    const std::string path = full_path.substr(0, kMaxQuotedChars);
    std::string best;
    size_t best_score = std::numeric_limits<size_t>::max();
    for (const std::string& known : KnownPaths()) {
        const size_t score =
            std::min(EditDistance(path, known), EditDistance(Leaf(path), Leaf(known)) + 1);
        if (score < best_score) {
            best_score = score;
            best = known;
        }
    }
    return best;
}

std::string Describe(const YAML::Node& node) {
    if (node.IsNull()) return "nothing (null)";
    if (node.IsSequence()) return "a list";
    if (node.IsMap()) return "a map";
    if (node.Tag() == "!") return "the string \"" + Excerpt(node.Scalar()) + "\"";
    if (node.Tag() != "?") return "a value tagged " + node.Tag();
    return "'" + Excerpt(node.Scalar()) + "'";
}

/// Walks the YAML maps, overriding the fields the file names.
class Loader {
public:
    explicit Loader(const std::string& file) : file_(file) {}

    void Visit(const YAML::Node& map, const std::string& prefix) {
        const std::vector<std::string> known = KnownPaths();
        for (const auto& entry : map) {
            const YAML::Node& name = entry.first;
            const YAML::Node& value = entry.second;
            if (!name.IsScalar()) Fail(name, prefix, "keys must be plain names");
            const std::string path = prefix.empty() ? name.Scalar() : prefix + "." + name.Scalar();
            const auto key = std::find_if(ConfigKeys().begin(), ConfigKeys().end(),
                                          [&](const ConfigKey& k) { return k.Path() == path; });
            if (key != ConfigKeys().end()) {
                Set(*key, name, value);
            } else if (std::find(known.begin(), known.end(), path) != known.end()) {
                if (value.IsNull()) continue;  // a section with every key commented out
                if (!value.IsMap())
                    Fail(name, path, "is a section: expects a map of keys, got " + Describe(value));
                Visit(value, path);
            } else {
                Fail(name, path,
                     std::string("unknown ") + (prefix.empty() ? "section or " : "") +
                         "key; did you mean '" + ClosestPath(path) + "'?");
            }
        }
    }

    [[noreturn]] void Fail(const YAML::Node& node, const std::string& path,
                           const std::string& message) const {
        std::ostringstream text;
        text << file_;
        if (!node.Mark().is_null()) text << ":" << node.Mark().line + 1;
        text << ": " << (path.empty() ? "(top level)" : Excerpt(path)) << ": " << message;
        throw InputError(text.str());
    }

    const PipelineConfig& config() const { return config_; }

private:
    void Set(const ConfigKey& key, const YAML::Node& name, const YAML::Node& value) {
        const std::string got = Describe(value);
        const bool plain = value.IsScalar() && value.Tag() == "?";
        const std::string text = plain ? value.Scalar() : std::string();
        std::visit(
            [&](auto accessor) {
                using T = std::remove_reference_t<decltype(accessor(config_))>;
                if constexpr (std::is_same_v<T, int>) {
                    const std::optional<int> v = plain ? ParseInt(text) : std::nullopt;
                    if (!v) Fail(name, key.Path(), "expects an integer (int), got " + got);
                    accessor(config_) = *v;
                } else if constexpr (std::is_same_v<T, double>) {
                    const std::optional<double> v = plain ? ParseDouble(text) : std::nullopt;
                    if (!v)
                        Fail(name, key.Path(),
                             "expects a number (double; .inf for infinity), got " + got);
                    accessor(config_) = *v;
                } else if constexpr (std::is_same_v<T, std::string>) {
                    if (!value.IsScalar())
                        Fail(name, key.Path(), "expects a string, got " + got);
                    accessor(config_) = value.Scalar();
                } else {
                    if (!plain || (text != "true" && text != "false"))
                        Fail(name, key.Path(), "expects true or false (bool), got " + got);
                    accessor(config_) = text == "true";
                }
            },
            key.field);
    }

    const std::string& file_;
    PipelineConfig config_;  ///< defaults, overridden key by key
};

}  // namespace

std::string FormatValue(const ConfigKey& key, const PipelineConfig& config) {
    PipelineConfig copy = config;  // the accessors take a mutable config
    return std::visit(
        [&](auto accessor) -> std::string {
            using T = std::remove_reference_t<decltype(accessor(copy))>;
            if constexpr (std::is_same_v<T, bool>) {
                return accessor(copy) ? "true" : "false";
            } else if constexpr (std::is_same_v<T, int>) {
                return std::to_string(accessor(copy));
            } else if constexpr (std::is_same_v<T, std::string>) {
                return QuoteYaml(accessor(copy));
            } else {
                return FormatDouble(accessor(copy));
            }
        },
        key.field);
}

namespace {

/// The config of a parsed YAML file: the defaults with the file's keys applied, validated.
PipelineConfig ConfigFromYaml(const YAML::Node& root, const std::string& name_for_errors) {
    Loader loader(name_for_errors);
    if (!root.IsNull()) {  // an empty file (or only comments) keeps every default
        if (!root.IsMap())
            loader.Fail(root, "", "expects a map of sections and keys, got " + Describe(root));
        loader.Visit(root, "");
    }
    const std::string error = Validate(loader.config());
    if (!error.empty()) throw InputError(name_for_errors + ": invalid configuration: " + error);
    return loader.config();
}

}  // namespace

PipelineConfig LoadConfigFromString(const std::string& yaml, const std::string& name_for_errors) {
    return ConfigFromYaml(ParseYaml(yaml, name_for_errors), name_for_errors);
}

PipelineConfig LoadConfig(const std::string& yaml_path) {
    return ConfigFromYaml(LoadYamlFile(yaml_path), yaml_path);
}

std::string DumpConfig(const PipelineConfig& config) {
    constexpr size_t kCommentColumn = 40;
    std::ostringstream out;
    out << "# dynobs configuration: every key with its value. The defaults live in the C++\n"
           "# structs; a config file needs only the keys it changes (see config/README.md).\n";
    std::vector<std::string> open;  // the sections of the previous key, outermost first
    for (const ConfigKey& key : ConfigKeys()) {
        std::vector<std::string> parts;
        std::istringstream section(key.section);
        for (std::string part; std::getline(section, part, '.');) parts.push_back(part);
        size_t common = 0;
        while (common < open.size() && common < parts.size() && open[common] == parts[common])
            ++common;
        if (common == 0 && (!parts.empty() || !open.empty())) out << "\n";
        for (size_t i = common; i < parts.size(); ++i)
            out << std::string(2 * i, ' ') << parts[i] << ":\n";
        open = parts;
        std::string line =
            std::string(2 * parts.size(), ' ') + key.name + ": " + FormatValue(key, config);
        line.resize(std::max(line.size(), kCommentColumn), ' ');
        out << line << "  # [" << key.unit << "] " << key.description << "\n";
    }
    return out.str();
}

std::string ConfigReferenceTable() {
    const PipelineConfig defaults;
    std::ostringstream out;
    out << "| key | type | default | unit | description |\n|---|---|---|---|---|\n";
    for (const ConfigKey& key : ConfigKeys()) {
        std::string description;
        for (const char* c = key.description; *c != '\0'; ++c)
            description += *c == '|' ? std::string("\\|") : std::string(1, *c);
        out << "| `" << key.Path() << "` | " << key.TypeName() << " | "
            << FormatValue(key, defaults) << " | " << key.unit << " | " << description << " |\n";
    }
    return out.str();
}

}  // namespace dynobs
