#include "dynobs/io/yaml_file.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/input_limits.hpp"

namespace dynobs {
namespace {

std::string LineOf(const YAML::Node& node) { return std::to_string(node.Mark().line + 1); }

/// Throws for the first key that repeats within a mapping, anywhere below `node`, and when the
/// document, its aliases expanded, has more than kMaxYamlNodes nodes (`visited` counts them).
void CheckNoDuplicateKeys(const YAML::Node& node, const std::string& path, const std::string& name,
                          size_t& visited) {
    if (++visited > kMaxYamlNodes)
        throw InputError(name + ":" + LineOf(node) + ": more than " +
                         std::to_string(kMaxYamlNodes) + " YAML nodes with its aliases expanded (at '" +
                         Excerpt(path) + "'): an alias bomb?");
    if (node.IsSequence()) {
        for (size_t i = 0; i < node.size(); ++i)
            CheckNoDuplicateKeys(node[i], path + "[" + std::to_string(i) + "]", name, visited);
        return;
    }
    if (!node.IsMap()) return;
    std::map<std::string, YAML::Node> seen;  // key text -> its first key node
    for (const auto& entry : node) {
        const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "(not text)";
        const std::string key_path = path.empty() ? key : path + "." + key;
        const auto [first, added] = seen.emplace(key, entry.first);
        if (!added)
            throw InputError(name + ":" + LineOf(entry.first) + ": duplicate key '" +
                             Excerpt(key_path) + "' (first at line " + LineOf(first->second) + ")");
        CheckNoDuplicateKeys(entry.second, key_path, name, visited);
    }
}

}  // namespace

YAML::Node ParseYaml(const std::string& text, const std::string& name) {
    CheckSize(name, text.size(), kMaxYamlBytes);
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        std::ostringstream message;
        message << name << ":" << e.mark.line + 1 << ":" << e.mark.column + 1
                << ": YAML syntax error: " << e.msg;
        throw InputError(message.str());
    }
    size_t visited = 0;
    CheckNoDuplicateKeys(root, "", name, visited);
    return root;
}

YAML::Node LoadYamlFile(const std::string& path) {
    if (!std::filesystem::is_regular_file(path))
        throw InputError(path + ": file not found (or not a regular file)");
    CheckFileSize(path, kMaxYamlBytes);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open the file");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw InputError(path + ": cannot read the file");
    return ParseYaml(text.str(), path);
}

}  // namespace dynobs
