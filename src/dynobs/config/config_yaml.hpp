#pragma once
/// YAML <-> PipelineConfig. The C++ structs hold every default (STYLE.md section 2); a YAML file
/// only overrides the keys it names. One table (ConfigKeys()) lists every key once; loading,
/// dumping and the reference table of config/README.md are all generated from it.
#include <string>
#include <variant>
#include <vector>

#include "dynobs/pipeline/pipeline.hpp"

namespace dynobs {

/// One configuration key: a field of PipelineConfig, reached through an accessor whose return
/// type (int&, double&, bool& or std::string&) is the key's type.
struct ConfigKey {
    using Field = std::variant<int& (*)(PipelineConfig&), double& (*)(PipelineConfig&),
                               bool& (*)(PipelineConfig&), std::string& (*)(PipelineConfig&)>;
    const char* section;      ///< PipelineConfig member path ("motion.kalman"), "" for top level
    const char* name;         ///< the field name, which is also the YAML key
    Field field;              ///< accessor of the field
    const char* unit;         ///< the field comment's unit ("m", "s", "px"; "-" if none)
    const char* description;  ///< the field's comment in its config struct, as written there
    /// "section.name", or "name" at the top level: the key as error messages name it.
    std::string Path() const;
    /// "int", "double", "bool" or "string".
    const char* TypeName() const;
};

/// Every key, grouped by section in PipelineConfig member order; each field appears once.
const std::vector<ConfigKey>& ConfigKeys();

/// The value of a key in `config` as YAML text (doubles in their shortest exact form).
std::string FormatValue(const ConfigKey& key, const PipelineConfig& config);

/// Defaults overridden by the keys in the YAML file. Throws InputError naming the file (and the
/// key and line where there is one) for an unreadable file, a syntax error, an unknown section or
/// key (with the closest known key), a value of the wrong type, or a config that fails Validate.
PipelineConfig LoadConfig(const std::string& yaml_path);

/// As LoadConfig on the text `yaml`; `name_for_errors` stands for the file name in messages.
PipelineConfig LoadConfigFromString(const std::string& yaml, const std::string& name_for_errors);

/// YAML of every key and its value, grouped by section, each line commented with
/// "# [unit] description". LoadConfigFromString(DumpConfig(c), ...) reproduces c exactly.
std::string DumpConfig(const PipelineConfig& config);

/// Markdown table of every key ("| key | type | default | unit | description |" rows, with the
/// defaults of PipelineConfig{}), the reference of config/README.md.
std::string ConfigReferenceTable();

}  // namespace dynobs
