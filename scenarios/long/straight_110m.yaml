# A 110 m straight drive for the rolling cost grid (tests/test_rolling_grid.cpp; not part of the
# suite, which is scenarios/*.yaml). Cheap on purpose: 376x240 at 10 Hz, 600 frames. The robot
# drives along +x at 2 m/s past a 0.4 m pillar every 10 m (alternating sides, 1.5 m off its
# path), stops at x = 110 m with one more pillar 3 m ahead, and a person walks into view
# from the left 4.5 m ahead, across and back.
name: straight_110m
description: robot drives 110 m straight at 2 m/s past 12 pillars; a person crosses ahead at the end
duration_s: 60
rig: {width: 376, height: 240, frame_rate_hz: 10}
camera:
  path: {waypoints: [[0, 0], [110, 0]], speed_mps: 2.0}
world:
  - {type: pillar, centre: [5, 1.5]}
  - {type: pillar, centre: [15, -1.5]}
  - {type: pillar, centre: [25, 1.5]}
  - {type: pillar, centre: [35, -1.5]}
  - {type: pillar, centre: [45, 1.5]}
  - {type: pillar, centre: [55, -1.5]}
  - {type: pillar, centre: [65, 1.5]}
  - {type: pillar, centre: [75, -1.5]}
  - {type: pillar, centre: [85, 1.5]}
  - {type: pillar, centre: [95, -1.5]}
  - {type: pillar, centre: [105, 1.5]}
  - {type: pillar, centre: [113, -1.5]}
agents:
  - path: {waypoints: [[114.5, 6.0], [114.5, -0.5], [114.5, 6.0]], speed_mps: 1.0,
           start_delay_s: 49.0}
writer: {write_gt_images: false}
