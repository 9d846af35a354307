# Every section of a scenario once (docs/scenario-format.md), for the fuzzer to start from.
name: full_sections
description: rig, camera, render, writer, detector and every world and agent type
seed: 7
duration_s: 3
rig: {width: 320, height: 240, hfov_deg: 70, baseline_m: 0.12, frame_rate_hz: 10}
camera:
  path: {waypoints: [[0, 0], [2, 0], [2, 1]], speed_mps: 0.5, start_delay_s: 0.5, segment_speeds_mps: [0.5, 0.2]}
  height_m: 1.1
  tilt_deg: 5
  yaw_follows_path: false
  yaw_deg: 10
  yaw_rate_dps: 2
render: {num_threads: 1, noise_sigma: 1.5, ambient: 0.3, gain: 230, sky_grey: 180, light_dir_world: [-0.5, -0.3, 1], motion_blur_samples: 2, shutter_s: 0.01}
writer: {pose_noise_m: 0.01, pose_noise_deg: 0.2, noise_seed: 3, static_map_spacing_m: 0.1, write_gt_images: true, write_detections: true}
detector: {miss_rate: 0.1, false_positive_rate: 0.05, box_noise_px: 2, min_height_px: 20, min_visible_fraction: 0.3}
floor_texture: {albedo: 0.5, contrast: 0.3, cell_m: 0.2, octaves: 3, seed: 11}
world:
  - {type: wall, from: [0, 2], to: [6, 2], height_m: 2.5, thickness_m: 0.2, doorways: [{at_m: 2, width_m: 1, height_m: 2}]}
  - {type: table, centre: [4, -1], size_m: [1.2, 0.8], height_m: 0.75, top_thickness_m: 0.05, leg_m: 0.06}
  - {type: pillar, centre: [5, 1], size_m: [0.4, 0.4], height_m: 2.5}
  - {type: box, min: [6, -1, 0], max: [6.5, -0.5, 0.5], texture: {specular: 0.5, specular_exponent: 20}}
agents:
  - type: person
    path: {waypoints: [[3, -2], [3, 2]], speed_mps: 1.2}
    height_m: 1.75
    stride_m: 0.7
    texture: {albedo: 0.4}
    legs_texture: {albedo: 0.2}
    skin_texture: {albedo: 0.8}
    group: {count: 3, spacing_m: 0.6}
  - {type: object, shape: sphere, footprint_m: 0.4, height_m: 0.4, path: {waypoints: [[5, 0], [1, 0]], speed_mps: 0.8}}
