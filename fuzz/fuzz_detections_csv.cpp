// detections.csv of dynobs detect and the file detector backend.
#include "dynobs/io/detections_csv.hpp"
#include "fuzz_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return dynobs::fuzz::ParseStream(data, size, "detections.csv", dynobs::ReadDetections);
}
