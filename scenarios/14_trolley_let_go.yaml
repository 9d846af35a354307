# 14. A traveller pushes a luggage trolley across the robot's view in a station, lets it go at
#     5 s and walks on while it rolls out and stops (pushed_by with release_s and coast_tau_s).
#     Hard: while pushed, person and trolley are one moving cluster with one detector box; after
#     the release the trolley is a moving object with no person near it and no detection, which
#     then comes to rest and must turn static, while she walks away from it.
name: 14_trolley_let_go
description: robot at 0.2 m/s; a person pushes a luggage trolley across, lets it go at 5 s (it rolls on for about 1 m and stops) and walks on
duration_s: 11
camera:
  path: {waypoints: [[0, 0], [2, 0]], speed_mps: 0.2}
world:
  - {type: room, min: [-2, -6], max: [14, 6], height_m: 3.5}
  - {type: pillar, centre: [8, 3.5], size_m: [0.5, 0.5], height_m: 3.5}
  - {type: table, centre: [9, -3.5], size_m: [2.0, 0.5], height_m: 0.45}
agents:
  - height_m: 1.76
    path: {waypoints: [[4.2, -5.0], [4.2, 0.2], [9.5, 2.5]], speed_mps: 1.0}
  - type: object
    height_m: 1.0
    footprint_m: [0.9, 0.6]
    pushed_by: {agent: 0, offset_m: [0.85, 0.0], release_s: 5.0, coast_tau_s: 1.0}
  - height_m: 1.68
    path: {waypoints: [[10.5, -5.0], [10.5, 5.0]], speed_mps: 1.1, start_delay_s: 2.0}
