# 1. Robot standing, two people crossing in front of it in opposite directions.
name: 01_standing_two_crossing
description: robot standing; two people cross 3 m and 4.5 m ahead in opposite directions
duration_s: 12
world:
  - {type: room, min: [-2, -5], max: [10, 5]}
  - {type: pillar, centre: [7, -3], size_m: [0.4, 0.4]}
  - {type: table, centre: [6, 3]}
agents:
  - type: person
    height_m: 1.72
    path: {waypoints: [[3.0, -4.0], [3.0, 4.0]], speed_mps: 1.2, start_delay_s: 1.0}
  - type: person
    height_m: 1.85
    path: {waypoints: [[4.5, 4.0], [4.5, -4.0]], speed_mps: 1.0, start_delay_s: 3.0}
