#pragma once
/// Scenario files of the simulator (docs/scenario-format.md): YAML -> sim::Scene plus the
/// sensor (sim::RenderConfig) and writer (SimWriterOptions) settings. Every key only overrides
/// the default of the C++ struct field of the same name. Unknown keys, wrong types and invalid
/// values throw InputError "FILE:LINE: key 'a.b[2].c': message".
#include <cstdint>
#include <string>

#include "dynobs/sim/renderer.hpp"
#include "dynobs/sim/scene.hpp"
#include "dynobs/sim_io/sim_writer.hpp"

namespace dynobs {

/// Everything `dynobs sim` needs to render one scenario.
struct Scenario {
    std::string name;         ///< the `name` key, else the file stem
    std::string description;  ///< free text
    std::uint64_t seed{1};    ///< simulator seed (textures, noise); `--seed` overrides it
    sim::Scene scene;
    sim::RenderConfig render;
    SimWriterOptions writer;
};

/// Reads and validates a scenario file.
Scenario LoadScenario(const std::string& path);
/// Parses scenario YAML text; `source` names it in error messages (a path or "<string>").
Scenario ParseScenario(const std::string& yaml_text, const std::string& source);

}  // namespace dynobs
