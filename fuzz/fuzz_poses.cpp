// poses.txt, the TUM pose format of a dataset.
#include "dynobs/io/poses.hpp"
#include "fuzz_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return dynobs::fuzz::ParseStream(data, size, "poses.txt", dynobs::ReadPoses);
}
