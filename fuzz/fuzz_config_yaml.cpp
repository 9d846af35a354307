// A --config YAML file: overrides of PipelineConfig, then its Validate.
#include "dynobs/config/config_yaml.hpp"
#include "fuzz_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return dynobs::fuzz::ParseText(data, size, [](const std::string& text) {
        dynobs::LoadConfigFromString(text, "config.yaml");
    });
}
