#pragma once
/// The contract every harness checks: a parser given any bytes returns a value or throws one of
/// the project's own errors (InputError for bad input, ConfigError for a bad config value), whose
/// message names the file. Any other exception escapes LLVMFuzzerTestOneInput, std::terminate
/// aborts, and libFuzzer saves the input as a crash, as it does for ASan/UBSan reports.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "dynobs/core/config_error.hpp"
#include "dynobs/io/errors.hpp"

namespace dynobs::fuzz {

/// parse(text) of the fuzzer's bytes; always 0 (libFuzzer's "keep going").
template <typename Parse>
int ParseText(const std::uint8_t* data, std::size_t size, Parse parse) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        parse(text);
    } catch (const InputError&) {
    } catch (const ConfigError&) {
    }
    return 0;
}

/// read(stream, name) of the fuzzer's bytes, for the readers of stream-based files.
template <typename Read>
int ParseStream(const std::uint8_t* data, std::size_t size, const char* name, Read read) {
    return ParseText(data, size, [&](const std::string& text) {
        std::istringstream in(text);
        read(in, name);
    });
}

}  // namespace dynobs::fuzz
