// The CSV inputs of dynobs eval-mot: each input goes to both readers, ground-plane points and
// MOTChallenge boxes.
#include "dynobs/io/mot_csv.hpp"
#include "fuzz_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    dynobs::fuzz::ParseStream(data, size, "gt_points.csv", dynobs::ReadMotPoints);
    return dynobs::fuzz::ParseStream(data, size, "gt_boxes.csv", dynobs::ReadMotBoxes);
}
