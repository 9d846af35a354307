# 20. An adult with a child (1.1 m) and a dog-sized object (0.6 x 0.25 x 0.45 m) in a station
#     hall: the child stops, then runs to catch up; the dog darts about near the robot in
#     stop-and-go bursts at 2 m/s. Hard: small, low agents (the child's box is small at range,
#     the dog gets no detector box), short fast bursts between stops, a group of three.
name: 20_child_and_dog
description: standing robot; an adult and a 1.1 m child cross (the child stops, then runs), a dog-sized object darts about in stop-and-go bursts
duration_s: 11
world:
  - {type: room, min: [-2, -6], max: [12, 6], height_m: 3.5}
  - {type: pillar, centre: [7.5, -2.5], size_m: [0.5, 0.5], height_m: 3.5}
  - {type: table, centre: [8, 3], size_m: [1.8, 0.5], height_m: 0.45}
agents:
  - height_m: 1.8
    path: {waypoints: [[4.8, -4.5], [4.8, 4.5]], speed_mps: 0.9, start_delay_s: 0.5}
  - height_m: 1.1
    stride_m: 0.9
    path:
      waypoints: [[4.1, -3.8], [4.1, -0.5], [4.1, 4.5]]
      speed_mps: 0.9
      start_delay_s: 0.5
      waits_s: [0, 2.0, 0]
      segment_speeds_mps: [0.9, 1.8]
  - type: object
    height_m: 0.45
    footprint_m: [0.6, 0.25]
    path:
      waypoints: [[3.6, -3.0], [2.6, -0.8], [3.4, 0.6], [2.2, 1.6], [3.0, 3.5]]
      speed_mps: 2.0
      start_delay_s: 1.0
      waits_s: [0, 1.5, 1.0, 2.0, 0]
