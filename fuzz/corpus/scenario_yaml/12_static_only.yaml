# 12. Static-only scene with the robot moving: anything reported dynamic is a false positive.
name: 12_static_only
description: robot drives an L-shaped path (1.0 m/s, then 0.5 m/s after the turn) through a furnished room and a doorway; nothing moves
duration_s: 16
camera:
  path: {waypoints: [[0, 0], [6, 0], [6, 3]], segment_speeds_mps: [1.0, 0.5]}
world:
  - {type: room, min: [-2, -4], max: [10, 6]}
  - type: wall
    from: [3, 2]
    to: [10, 2]
    doorways: [{at_m: 3.0, width_m: 1.2}]
  - {type: table, centre: [4, -2.5]}
  - {type: table, centre: [8.5, -1.5], size_m: [0.8, 0.8], height_m: 1.0}
  - {type: pillar, centre: [8, 0.5], size_m: [0.4, 0.4]}
  - {type: box, min: [1.5, 3, 0], max: [2.3, 3.8, 0.9]}
