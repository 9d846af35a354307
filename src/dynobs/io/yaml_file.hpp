#pragma once
/// The one way every YAML the project reads (calib.yaml, --config files, scenarios) is loaded:
/// a size cap, syntax errors and duplicate keys as InputError naming the file and line.
#include <yaml-cpp/yaml.h>

#include <string>

namespace dynobs {

/// Parses `text` (at most kMaxYamlBytes) as YAML; `name` is the file named in errors.
/// InputError "name:line:column: YAML syntax error: ..." for bad syntax, and
/// "name:line: duplicate key 'a.b' (first at line n)" for a key repeated within one mapping
/// (yaml-cpp keeps both and its lookups silently take the first).
YAML::Node ParseYaml(const std::string& text, const std::string& name);

/// ParseYaml of a file; InputError when it is missing, not a regular file, unreadable, or larger
/// than kMaxYamlBytes (checked before reading).
YAML::Node LoadYamlFile(const std::string& path);

}  // namespace dynobs
