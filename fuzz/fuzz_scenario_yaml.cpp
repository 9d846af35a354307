// A simulator scenario YAML (docs/scenario-format.md), with the scene it builds.
#include "dynobs/sim_io/scenario_yaml.hpp"
#include "fuzz_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return dynobs::fuzz::ParseText(
        data, size, [](const std::string& text) { dynobs::ParseScenario(text, "scenario.yaml"); });
}
