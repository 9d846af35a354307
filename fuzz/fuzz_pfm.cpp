// A PFM ground-truth disparity of dynobs eval-disparity (decoded by OpenCV).
#include "dynobs/report/eval_io.hpp"
#include "fuzz_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return dynobs::fuzz::ParseText(data, size, [](const std::string& bytes) {
        dynobs::DecodePfmDisparity(bytes, "disp0.pfm");
    });
}
