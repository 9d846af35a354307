# 9. Low-texture walls and a shiny floor (stereo matching fails, as in the paper's Fig. 3),
#    plus an exposure step and a bright window.
name: 09_low_texture_shiny_floor
description: robot drives slowly; textureless walls, a shiny low-texture floor with ceiling-light highlights, one person
duration_s: 14
camera:
  path: {waypoints: [[0, 0], [4, 0]], speed_mps: 0.3}
floor_texture: {albedo: 0.45, contrast: 0.02, specular: 0.8, specular_exponent: 80}
lights: [[5, -1.5, 2.8], [8, 1.5, 2.8], [10.5, 0, 2.8]]
exposure:
  - {time_s: 7.0, factor: 0.75}
world:
  - type: room
    min: [-2, -4]
    max: [11, 4]
    texture: {albedo: 0.7, contrast: 0.01}
  - type: box
    min: [7, 3.95, 0.9]
    max: [9, 4.0, 2.2]
    texture: {albedo: 0.95, contrast: 0.02, emission: 0.6}
  - type: pillar
    centre: [6, -2.5]
    size_m: [0.5, 0.5]
    texture: {albedo: 0.6, contrast: 0.01}
agents:
  - path: {waypoints: [[5, -3.5], [5, 3.5]], speed_mps: 1.1, start_delay_s: 2.0}
