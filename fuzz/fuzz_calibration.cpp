// calib.yaml, both forms (pinhole and rig, rectified with cv::stereoRectify).
#include "dynobs/io/calibration.hpp"
#include "fuzz_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return dynobs::fuzz::ParseText(
        data, size, [](const std::string& text) { dynobs::ParseCalibration(text, "calib.yaml"); });
}
