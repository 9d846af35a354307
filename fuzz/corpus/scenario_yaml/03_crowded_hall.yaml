# 3. A crowded hall: ten people (two groups side by side) with mutual occlusions.
name: 03_crowded_hall
description: standing robot in a 16 x 14 m hall; 10 people crossing and walking in groups, mutual occlusions
duration_s: 15
world:
  - {type: room, min: [-2, -7], max: [14, 7], height_m: 4.0}
  - {type: pillar, centre: [8, 2], size_m: [0.6, 0.6], height_m: 4.0}
  - {type: table, centre: [10, -3]}
agents:
  - {path: {waypoints: [[3, -5], [3, 5]], speed_mps: 1.2}, height_m: 1.78}
  - {path: {waypoints: [[4, 5], [4, -5]], speed_mps: 1.0}, height_m: 1.65}
  - {path: {waypoints: [[5.5, -6], [5.5, 6]], speed_mps: 0.8, start_delay_s: 1.0}, height_m: 1.92}
  - {path: {waypoints: [[9, 4], [2.5, -4]], speed_mps: 1.3}, height_m: 1.55}
  - {path: {waypoints: [[7, -5], [7, 5], [3, 5]], speed_mps: 1.1, start_delay_s: 0.5}, height_m: 1.8}
  - path: {waypoints: [[11, -5], [6, 4]], speed_mps: 1.0}
    group: {count: 3, spacing_m: 0.7}
    height_m: 1.7
  - path: {waypoints: [[2, 6], [10, -5]], speed_mps: 1.2, start_delay_s: 3.0}
    group: {count: 2, spacing_m: 0.65}
    height_m: 1.75
