#pragma once
/// The small scenario that the recording round trips render (test_cli_bags.cpp, ROS 1 bags;
/// test_cli_mcap.cpp, ROS 2 recordings): 1.5 s at 20 Hz, 376x240, the camera driving along x at
/// 0.5 m/s while a person crosses 4 m ahead at 1.2 m/s (the simulated detector boxes them).
namespace dynobs::test {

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
/// Its frames.
inline constexpr int kCrossingFrames = 30;

}  // namespace dynobs::test
