#pragma once
/// The crossing scenario of the CLI's recording tests (test_cli_bags, test_cli_mcap,
/// test_cli_mcap_out) and its ground truth.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "temp_dir.hpp"

namespace dynobs::test {

/// 1.5 s at 20 Hz, 376x240: the camera drives along x at 0.5 m/s while a person crosses 4 m
/// ahead at 1.2 m/s (the simulated detector boxes them).
inline constexpr const char* kCrossingScenario = R"(name: bag_crossing
duration_s: 1.5
rig: {width: 376, height: 240}
camera:
  path: {waypoints: [[0, 0], [4, 0]], speed_mps: 0.5}
world:
  - {type: room, min: [-2, -4], max: [10, 6]}
agents:
  - {type: person, path: {waypoints: [[4, -2], [4, 2]], speed_mps: 1.2}}
writer: {static_map_spacing_m: 0}
)";
inline constexpr int kCrossingFrames = 30;

/// The scenario rendered into DIR/data (no ground-truth images) and, with `option` (--bag,
/// --mcap), into DIR/NAME as a recording, with `flags`; DIR/NAME, or DIR/data without `option`.
inline std::filesystem::path RenderCrossing(const TempDir& dir, const std::string& option = "",
                                            const std::string& name = "",
                                            const std::string& flags = "") {
    const std::string scenario = dir.Write("scenario.yaml", kCrossingScenario);
    const std::string recording = option.empty() ? "" : " " + option + " " + dir.dir() + "/" + name;
    const CliResult r = RunCli("sim " + scenario + " --out " + dir.dir() + "/data --no-gt-images" +
                               recording + " " + flags);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return option.empty() ? dir.path / "data" : dir.path / name;
}

/// DIR/file.yaml: a config whose people detector is the file backend on DIR/data/detections.csv
/// (the simulated boxes that `sim --bag` and `sim --mcap` write as the people topic), every box
/// kept; its path.
inline std::string FileDetectorConfig(const TempDir& dir) {
    return dir.Write("file.yaml",
                     "detect_people: true\npeople_detector:\n  backend: file\n  model: " +
                         dir.dir() + "/data/detections.csv\n  confidence_threshold: 0.0\n");
}

/// gt/objects.csv: the person's x-y by frame time (rounded to ms).
inline std::map<long, Eigen::Vector2d> PersonTrack(const std::filesystem::path& objects_csv) {
    std::map<long, Eigen::Vector2d> track;
    std::istringstream in(ReadFile(objects_csv));
    std::string line;
    std::getline(in, line);  // header: frame,time,id,class,x,y,...
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::istringstream fields(line);
        for (std::string v; std::getline(fields, v, ',');) f.push_back(v);
        track[std::lround(std::stod(f[1]) * 1000)] = {std::stod(f[4]), std::stod(f[5])};
    }
    return track;
}

}  // namespace dynobs::test
