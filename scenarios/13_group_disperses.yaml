# 13. A group of four people standing and talking in a station concourse, who walk off one by
#     one in different directions while the robot drives slowly towards them. Hard: the four
#     stand within 1 m of each other (one cluster, overlapping detector boxes) facing each other
#     (heading_deg), so each must be split off and turn from static to dynamic at its own time
#     (2, 4, 6 and 8 s), and one of them stops again after a few steps (a wait at a waypoint).
name: 13_group_disperses
description: robot at 0.3 m/s towards a group of four standing in a station concourse; they walk off at 2, 4, 6 and 8 s, one stopping again on the way
duration_s: 11
camera:
  path: {waypoints: [[0, 0], [3, 0]], speed_mps: 0.3}
world:
  - {type: room, min: [-2, -7], max: [16, 7], height_m: 4.0}
  - {type: pillar, centre: [10, -4], size_m: [0.6, 0.6], height_m: 4.0}
  - {type: pillar, centre: [10, 4], size_m: [0.6, 0.6], height_m: 4.0}
  - {type: box, min: [13, -2, 0], max: [13.6, 2, 1.1]}
agents:
  - height_m: 1.74
    heading_deg: 35
    path: {waypoints: [[5.6, 0.0], [5.4, -6.0]], speed_mps: 1.2, start_delay_s: 2.0}
  - height_m: 1.62
    heading_deg: 114
    path:
      waypoints: [[6.3, -0.4], [8.5, -1.8], [12.5, -3.5]]
      speed_mps: 1.0
      start_delay_s: 4.0
      waits_s: [0, 2.0, 0]
  - height_m: 1.85
    heading_deg: -141
    path: {waypoints: [[6.4, 0.6], [10.5, 5.5]], speed_mps: 1.3, start_delay_s: 6.0}
  - height_m: 1.7
    heading_deg: -64
    path: {waypoints: [[5.7, 0.9], [4.2, 2.6], [1.0, 5.5]], speed_mps: 1.1, start_delay_s: 8.0}
