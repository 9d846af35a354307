# 16. A nurse pushes a hospital bed (2.1 x 0.95 m) down a 2.6 m corridor towards the robot,
#     which drives to the right-hand side and stops to let it pass; a visitor follows the bed.
#     Hard: a large low object fills half the corridor and comes within 0.5 m of the robot,
#     leaving the image at its border; it hides the nurse's and the visitor's legs, so the
#     people are seen above it only; the bed gets no detector box.
name: 16_hospital_bed_oncoming
description: robot drives to the side of a 2.6 m corridor and waits; a nurse pushes a 2.1 m bed towards it, a visitor walking behind
duration_s: 12
camera:
  path: {waypoints: [[0, -0.7], [3, -0.7]], speed_mps: 0.5}
world:
  - {type: room, min: [-2, -1.3], max: [22, 4.0], height_m: 2.7}
  - type: wall
    from: [-2, 1.4]
    to: [22, 1.4]
    doorways: [{at_m: 12.0, width_m: 1.2}]
  - {type: box, min: [7, -1.3, 0], max: [8.2, -0.9, 1.0]}
agents:
  - height_m: 1.66
    path: {waypoints: [[13.5, 0.25], [-1.5, 0.25]], speed_mps: 0.8}
  - type: object
    height_m: 0.75
    footprint_m: [2.1, 0.95]
    texture: {albedo: 0.75, contrast: 0.35}
    pushed_by: {agent: 0, offset_m: [1.35, 0.0]}
  - height_m: 1.82
    path: {waypoints: [[16, -0.1], [3, -0.1], [3, 0.5]], speed_mps: 0.8, start_delay_s: 1.0}
