# 2. Robot driving down a corridor; people approach it head-on and overtake it from behind.
name: 02_corridor_approach_overtake
description: robot at 0.6 m/s down a 3 m wide corridor with doorways; two people approach, one overtakes
duration_s: 16
camera:
  path: {waypoints: [[0, 0], [14, 0]], speed_mps: 0.6}
world:
  - {type: room, min: [-2, -1.5], max: [22, 4.5]}
  - type: wall
    from: [-2, 1.6]
    to: [22, 1.6]
    doorways: [{at_m: 9.0}, {at_m: 15.0, width_m: 1.2}]
  - {type: pillar, centre: [10, -1.2], size_m: [0.5, 0.5]}
agents:
  - type: person
    path: {waypoints: [[12, 0.6], [-1, 0.6]], speed_mps: 1.1, start_delay_s: 0.5}
  - type: person
    height_m: 1.6
    path: {waypoints: [[18, -0.5], [2, -0.7]], speed_mps: 1.3, start_delay_s: 4.0}
  - type: person
    height_m: 1.9
    path: {waypoints: [[-1.5, -0.7], [20, -0.7]], speed_mps: 1.5, start_delay_s: 2.0}
