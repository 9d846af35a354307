# 8. The robot turning in place while people walk (field-of-view change).
name: 08_turning_in_place
description: robot turns in place at 30 deg/s after 1 s while three people walk around it
duration_s: 14
camera:
  path: {waypoints: [[0, 0]], start_delay_s: 1.0}
  yaw_rate_dps: 30
world:
  - {type: room, min: [-6, -6], max: [6, 6]}
  - {type: pillar, centre: [-3, 3], size_m: [0.5, 0.5]}
  - {type: table, centre: [3, -3.5]}
agents:
  - path: {waypoints: [[3, -4], [3, 4]], speed_mps: 1.0}
  - path: {waypoints: [[-4, 3], [4, 3]], speed_mps: 1.2, start_delay_s: 2.0}
  - path: {waypoints: [[-3, -4.5], [-3, 4.5]], speed_mps: 0.9}
    height_m: 1.6
