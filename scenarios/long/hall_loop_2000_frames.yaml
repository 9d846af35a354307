# A long run for the memory check of docs/PERFORMANCE.md (not part of the suite, which is
# scenarios/*.yaml): 100 s at 20 Hz = 2,000 stereo frames. The robot drives laps of a hall while
# four people walk back and forth across it; peak memory must stay flat with sequence length.
name: hall_loop_2000_frames
description: robot laps a 14 x 12 m hall for 100 s at 0.6 m/s; four people walk back and forth
duration_s: 100
camera:
  path:
    waypoints: [[0, -3], [8, -3], [8, 3], [0, 3], [0, -3], [8, -3], [8, 3], [0, 3], [0, -3],
                [8, -3], [8, 3], [0, 3], [0, -3], [8, -3], [8, 3], [0, 3], [0, -3]]
    speed_mps: 0.6
world:
  - {type: room, min: [-3, -6], max: [11, 6], height_m: 3.5}
  - {type: pillar, centre: [4, 0], size_m: [0.6, 0.6], height_m: 3.5}
  - {type: table, centre: [9.5, -4.5]}
agents:
  - path: {waypoints: [[2, -5], [2, 5], [2, -5], [2, 5], [2, -5], [2, 5], [2, -5], [2, 5],
                       [2, -5], [2, 5], [2, -5]], speed_mps: 1.1}
  - path: {waypoints: [[6, 5], [6, -5], [6, 5], [6, -5], [6, 5], [6, -5], [6, 5], [6, -5],
                       [6, 5], [6, -5], [6, 5]], speed_mps: 1.0, start_delay_s: 2.0}
  - path: {waypoints: [[-2, 1], [10, 1], [-2, 1], [10, 1], [-2, 1], [10, 1], [-2, 1]],
           speed_mps: 0.9, start_delay_s: 5.0}
  - path: {waypoints: [[9, -1], [9, -1]], speed_mps: 0.5}
writer: {write_gt_images: false}
