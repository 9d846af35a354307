# 10. People between 4 and 6 m away, at the depth limit of the stereo camera.
name: 10_depth_limit
description: standing robot; three people walk 4-6 m away (crossing and radially)
duration_s: 14
world:
  - {type: room, min: [-2, -6], max: [12, 6]}
agents:
  - path: {waypoints: [[4.2, -4], [4.2, 4]], speed_mps: 1.0}
  - path: {waypoints: [[5.8, 4], [5.8, -4]], speed_mps: 1.2, start_delay_s: 2.0}
    height_m: 1.9
  - path: {waypoints: [[4.0, 1.0], [6.0, 1.5], [4.0, 2.0]], speed_mps: 0.5}
    height_m: 1.55
