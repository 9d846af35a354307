// A run's tracks.csv, read by dynobs eval.
#include "dynobs/report/eval_io.hpp"
#include "fuzz_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return dynobs::fuzz::ParseStream(data, size, "tracks.csv", dynobs::ReadTrackRows);
}
