# 21. The robot drives at 0.8 m/s through a hall of pillars with a drifting pose: poses.txt has
#     a random-walk drift (0.03 m/sqrt(s), 0.3 deg/sqrt(s)) beside per-frame white noise, as
#     an odometry's error. Hard: the error grows to about 10 cm and 1 deg per axis by the end,
#     so static pillars and walls are mapped at moving places and may look dynamic; one person
#     crosses between the pillars and one walks ahead slower than the robot.
name: 21_drifting_pose_pillars
description: robot at 0.8 m/s through a hall of pillars with a random-walk pose drift (0.03 m/sqrt(s), 0.3 deg/sqrt(s)) and white pose noise; two people
duration_s: 11
camera:
  path: {waypoints: [[0, 0], [10, 0]], speed_mps: 0.8}
writer:
  pose_noise_m: 0.003
  pose_noise_deg: 0.05
  pose_drift_m_per_sqrt_s: 0.03
  pose_drift_deg_per_sqrt_s: 0.3
  noise_seed: 21
world:
  - {type: room, min: [-2, -6], max: [22, 6], height_m: 4.0}
  - {type: pillar, centre: [4, -2.5], size_m: [0.5, 0.5], height_m: 4.0}
  - {type: pillar, centre: [4, 2.5], size_m: [0.5, 0.5], height_m: 4.0}
  - {type: pillar, centre: [8, -2.5], size_m: [0.5, 0.5], height_m: 4.0}
  - {type: pillar, centre: [8, 2.5], size_m: [0.5, 0.5], height_m: 4.0}
  - {type: pillar, centre: [12, -2.5], size_m: [0.5, 0.5], height_m: 4.0}
  - {type: pillar, centre: [12, 2.5], size_m: [0.5, 0.5], height_m: 4.0}
  - {type: pillar, centre: [16, -2.5], size_m: [0.5, 0.5], height_m: 4.0}
  - {type: pillar, centre: [16, 2.5], size_m: [0.5, 0.5], height_m: 4.0}
agents:
  - height_m: 1.78
    path: {waypoints: [[10, -5.5], [10, 5.5]], speed_mps: 1.2, start_delay_s: 3.0}
  - height_m: 1.65
    path: {waypoints: [[4.5, 0.8], [20, 0.8]], speed_mps: 0.5}
