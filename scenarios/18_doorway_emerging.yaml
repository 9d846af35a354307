# 18. The robot drives down an office corridor past doorways; people step out of them from
#     behind the wall 1-2 m ahead of it, one stopping in the doorway first. Hard: a person
#     appears within 2 m with no earlier track (born close and fast, partly hidden by the
#     door frame), and one stands in the doorway for 2 s before stepping into the corridor.
name: 18_doorway_emerging
description: robot at 0.6 m/s down an office corridor; people step out of two doorways 1-2 m ahead of it, one pausing in the doorway
duration_s: 11
camera:
  path: {waypoints: [[0, 0], [7, 0]], speed_mps: 0.6}
world:
  - {type: room, min: [-2, -1.3], max: [18, 5], height_m: 2.7}
  - type: wall
    from: [-2, 1.4]
    to: [18, 1.4]
    doorways: [{at_m: 6.0, width_m: 1.0}, {at_m: 10.5, width_m: 1.0}]
  - {type: wall, from: [7, 1.5], to: [7, 5], height_m: 2.7}
  - {type: table, centre: [3.5, 3.2], size_m: [1.4, 0.8]}
  - {type: box, min: [5, -1.3, 0], max: [6, -0.9, 1.2]}
agents:
  - height_m: 1.75
    path:
      waypoints: [[4.6, 2.4], [4.0, 2.0], [4.0, 0.6], [17, 0.6]]
      speed_mps: 1.2
      start_delay_s: 2.0
  - height_m: 1.64
    heading_deg: -90
    path:
      waypoints: [[9.2, 3.0], [8.5, 2.2], [8.5, 1.4], [8.5, 0.9], [-1.5, 0.9]]
      speed_mps: 1.0
      start_delay_s: 3.0
      waits_s: [0, 0, 2.0, 0, 0]
  - height_m: 1.86
    path: {waypoints: [[15, -0.6], [3, -0.6]], speed_mps: 1.2, start_delay_s: 2.5}
