# 15. Two people in a hospital corridor meet, stop to talk face to face for about 3-4 s (waits
#     at a waypoint, heading_deg towards each other) and then walk on, one towards the robot.
#     Hard: tracked people go dynamic -> static -> dynamic mid-track, 1.4 m apart; the track must
#     keep its id across the stop, and the one walking back passes the robot 0.8 m to its side.
name: 15_corridor_stop_to_talk
description: robot at 0.35 m/s down a 2.8 m wide hospital corridor; two people meet, stop to talk for 3-4 s, then walk on (one towards the robot)
duration_s: 12
camera:
  path: {waypoints: [[0, -0.2], [4, -0.2]], speed_mps: 0.35}
world:
  - {type: room, min: [-2, -1.4], max: [22, 1.4], height_m: 2.6}
  - {type: box, min: [9.5, -1.4, 0], max: [11.0, -1.0, 0.9]}
  - {type: box, min: [14, 1.05, 0], max: [14.6, 1.4, 1.6]}
  - type: box
    min: [5.5, 1.38, 0.9]
    max: [7.0, 1.4, 1.8]
    texture: {albedo: 0.8, contrast: 0.1}
agents:
  - height_m: 1.7
    heading_deg: -124
    path:
      waypoints: [[13, 0.8], [7.3, 0.8], [-1.5, 0.6]]
      speed_mps: 1.1
      waits_s: [0, 3.3, 0]
  - height_m: 1.6
    heading_deg: 56
    path:
      waypoints: [[2.5, -0.4], [6.5, -0.4], [20, -0.5]]
      speed_mps: 1.0
      waits_s: [0, 4.5, 0]
