# 17. The robot turns in place at 20 deg/s in an office while one person crosses 1.1 m in front
#     of it and another walks round it faster than it turns, leaves the view at its left border,
#     waits 2.5 s and is caught up by the view again. Hard: at 1.1 m the person is cut by the
#     image top (the head is out of view) and moves fast in the image; the turning camera adds
#     image motion to every static point; a person leaves and re-enters at the image border
#     (a track to end and take up again).
name: 17_turning_close_crossing
description: robot turns in place at 20 deg/s in an office; one person crosses 1.1 m ahead, another walks round it out of view and back in at the image border
duration_s: 11
camera:
  path: {waypoints: [[0, 0]], start_delay_s: 1.5}
  yaw_rate_dps: 20
world:
  - {type: room, min: [-5, -5], max: [6, 5], height_m: 2.7}
  - {type: table, centre: [3.5, -3.2], size_m: [1.4, 0.8]}
  - {type: table, centre: [-3, 3.5], size_m: [1.4, 0.8]}
  - {type: box, min: [5.5, 1.0, 0], max: [6.0, 3.0, 1.9]}
  - {type: pillar, centre: [-2.5, -2.5], size_m: [0.5, 0.5], height_m: 2.7}
agents:
  - height_m: 1.72
    path: {waypoints: [[1.1, -3.0], [1.1, 3.0], [-3.5, 3.0]], speed_mps: 1.2, start_delay_s: 0.8}
  - height_m: 1.8
    path:
      waypoints: [[2.4, 1.0], [1.6, 2.1], [-1.7, 2.0], [-2.8, 0.0], [-2.5, -2.5]]
      speed_mps: 1.4
      start_delay_s: 1.5
      waits_s: [0, 0, 2.5, 0, 0]
