# 6. A person standing still for several seconds, then walking.
name: 06_stand_then_walk
description: standing robot; a person stands 3.5 m ahead for 6 s, then walks to the right
duration_s: 14
world:
  - {type: room, min: [-2, -5], max: [10, 5]}
  - {type: table, centre: [5, 2.5]}
agents:
  - path: {waypoints: [[3.5, 0.5], [3.5, -4], [6, -4]], speed_mps: 1.1, start_delay_s: 6.0}
    height_m: 1.68
