# 19. A queue of five at a ticket counter in a station, seen from the side by a standing robot
#     turned 30 deg towards it: the first leaves, the others step up 0.7 m one after another, a
#     sixth joins at the end. Hard: people stand 0.7 m apart (clusters and detector boxes
#     merge) and move only in short slow steps (0.7 m/s for 1 s, then seconds standing),
#     rippling down the line: most of the time most of them are static people, and each is
#     dynamic only briefly.
name: 19_queue_at_counter
description: standing robot beside a queue of five at a counter; the first leaves, the rest step up 0.7 m one by one, a sixth joins the end
duration_s: 12
camera: {yaw_follows_path: false, yaw_deg: 30}
world:
  - {type: room, min: [-2, -6], max: [12, 6], height_m: 3.5}
  - {type: box, min: [3.8, 4.3, 0], max: [6.2, 5.0, 1.1]}
  - {type: box, min: [3.8, 5.0, 1.1], max: [6.2, 6.0, 2.5], texture: {albedo: 0.7}}
agents:
  - heading_deg: 90
    path: {waypoints: [[5, 3.6], [6.4, 3.6], [9.5, 0.5]], speed_mps: 1.1, start_delay_s: 2.0}
  - heading_deg: 90
    height_m: 1.66
    path:
      waypoints: [[5, 2.9], [5, 3.6], [6.4, 3.6], [9.5, -1.5]]
      speed_mps: 0.7
      start_delay_s: 2.8
      waits_s: [0, 4.2, 0, 0]
      segment_speeds_mps: [0.7, 1.1, 1.1]
  - heading_deg: 90
    height_m: 1.82
    path:
      waypoints: [[5, 2.2], [5, 2.9], [5, 3.6]]
      speed_mps: 0.7
      start_delay_s: 3.2
      waits_s: [0, 4.6, 0]
  - heading_deg: 90
    height_m: 1.58
    path:
      waypoints: [[5, 1.5], [5, 2.2], [5, 2.9]]
      speed_mps: 0.7
      start_delay_s: 3.6
      waits_s: [0, 4.8, 0]
  - heading_deg: 90
    height_m: 1.77
    path:
      waypoints: [[5, 0.8], [5, 1.5], [5, 2.2]]
      speed_mps: 0.7
      start_delay_s: 4.0
      waits_s: [0, 5.0, 0]
  - heading_deg: 90
    height_m: 1.7
    path:
      waypoints: [[1.5, -4.5], [5, -0.6], [5, 0.1], [5, 0.8]]
      speed_mps: 1.2
      start_delay_s: 0.5
      waits_s: [0, 0, 3.5, 0]
      segment_speeds_mps: [1.2, 0.7, 0.7]
