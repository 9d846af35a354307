#pragma once
/// The ETH BAHNHOF people annotations (../shared/data/eth-bahnhof-stereo/annotations/), for the
/// tests on real frames.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace dynobs::test {

/// ETH annotation boxes ("left/image_%08d_0.png": (x1, y1, x2, y2), ...;) in raw left-image
/// pixels, by image name, corners sorted.
inline std::map<std::string, std::vector<cv::Rect2f>> ReadIdl(const std::string& path) {
    std::map<std::string, std::vector<cv::Rect2f>> boxes;
    std::ifstream in(path);
    const std::regex name("\"([^\"]+)\"");
    const std::regex box(R"(\(\s*(-?\d+),\s*(-?\d+),\s*(-?\d+),\s*(-?\d+)\s*\))");
    for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (!std::regex_search(line, m, name)) continue;
        auto& frame = boxes[m[1]];
        for (std::sregex_iterator it(line.begin(), line.end(), box), end; it != end; ++it) {
            const float a = std::stof((*it)[1]), b = std::stof((*it)[2]);
            const float c = std::stof((*it)[3]), d = std::stof((*it)[4]);
            frame.emplace_back(std::min(a, c), std::min(b, d), std::abs(c - a), std::abs(d - b));
        }
    }
    return boxes;
}

}  // namespace dynobs::test
