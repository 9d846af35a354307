# 11. The robot at 1.2 m/s with a jogger at 3 m/s.
name: 11_fast_robot_jogger
description: robot drives at 1.2 m/s down a hall; a jogger at 3 m/s overtakes and another comes head-on
duration_s: 12
camera:
  path: {waypoints: [[0, 0], [14, 0]], speed_mps: 1.2}
render: {motion_blur_samples: 3, shutter_s: 0.015}
world:
  - {type: room, min: [-2, -4], max: [22, 4]}
  - {type: pillar, centre: [8, 2.5], size_m: [0.5, 0.5]}
  - {type: pillar, centre: [14, -2.5], size_m: [0.5, 0.5]}
agents:
  - path: {waypoints: [[-1.5, -1.0], [21, -1.0]], speed_mps: 3.0, start_delay_s: 1.0}
    stride_m: 2.4
    height_m: 1.8
  - path: {waypoints: [[21, 1.2], [-1, 1.2]], speed_mps: 3.0, start_delay_s: 2.0}
    stride_m: 2.4
    height_m: 1.65
