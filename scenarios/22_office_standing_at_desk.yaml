# 22. An office with desks and cabinets: one person stands still at a desk facing it all the
#     time (heading_deg), another walks between the desks, and a third walks to a cabinet,
#     stops there for 2.5 s and leaves; the robot drives slowly in. Hard: a person who never
#     moves must be a static person, not a dynamic track nor lost; desks hide the walkers' legs
#     (the cluster is the upper body only); cabinets are person-sized static boxes.
name: 22_office_standing_at_desk
description: robot at 0.3 m/s into an office; one person stands at a desk throughout, one walks between the desks, one stops at a cabinet for 2.5 s
duration_s: 11
camera:
  path: {waypoints: [[0, -0.4], [2.5, -0.4]], speed_mps: 0.3}
world:
  - {type: room, min: [-2, -4.5], max: [11, 5], height_m: 2.7}
  - {type: table, centre: [4.5, -2.2], size_m: [1.4, 0.8]}
  - {type: table, centre: [4.5, 2.2], size_m: [1.4, 0.8]}
  - {type: table, centre: [7.5, -2.2], size_m: [1.4, 0.8]}
  - {type: table, centre: [7.5, 2.2], size_m: [1.4, 0.8]}
  - {type: box, min: [4.3, 2.35, 0.75], max: [4.8, 2.4, 1.1]}
  - {type: box, min: [7.3, -2.4, 0.75], max: [7.8, -2.35, 1.1]}
  - {type: box, min: [10.4, -1.5, 0], max: [11, 0.5, 1.9]}
  - {type: box, min: [10.4, 2.5, 0], max: [11, 4.0, 1.2]}
agents:
  - height_m: 1.72
    heading_deg: 90
    path: {waypoints: [[4.5, 1.4]]}
  - height_m: 1.84
    path: {waypoints: [[9.5, -3.5], [6.0, -3.5], [6.0, 3.6], [9.5, 3.6]], speed_mps: 1.0, start_delay_s: 0.5}
  - height_m: 1.62
    path:
      waypoints: [[3.0, -2.5], [3.0, -1.0], [9.8, -0.5], [9.0, 3.0]]
      speed_mps: 1.3
      waits_s: [0, 0, 2.5, 0]
