// A PLY cloud, ascii or binary little-endian (the static map, eval inputs).
#include "dynobs/io/ply_reader.hpp"
#include "fuzz_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return dynobs::fuzz::ParseStream(
        data, size, "cloud.ply",
        [](std::istream& in, const char* name) { return dynobs::ReadPly(in, name); });
}
