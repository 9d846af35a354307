// Middlebury / ETH3D calib.txt of dynobs eval-disparity.
#include "dynobs/report/eval_io.hpp"
#include "fuzz_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return dynobs::fuzz::ParseStream(data, size, "calib.txt", dynobs::ReadMiddleburyCalib);
}
