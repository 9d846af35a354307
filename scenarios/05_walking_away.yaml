# 5. A person walking straight away from the camera (self-occlusion, only the back is seen).
name: 05_walking_away
description: standing robot; a person starts 1.5 m ahead and walks straight away to 10 m
duration_s: 12
world:
  - {type: room, min: [-2, -4], max: [13, 4]}
agents:
  - path: {waypoints: [[1.5, 0.1], [11, 0.1]], speed_mps: 1.0, start_delay_s: 1.0}
