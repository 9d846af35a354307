# 4. A person passing behind a pillar: a short full occlusion.
name: 04_pillar_occlusion
description: standing robot; a person walks behind a 0.8 m pillar 3 m ahead (about 1 s fully hidden)
duration_s: 12
world:
  - {type: room, min: [-2, -5], max: [10, 5]}
  - {type: pillar, centre: [3, 0], size_m: [0.8, 0.8]}
agents:
  - path: {waypoints: [[5, -4], [5, 4]], speed_mps: 1.0, start_delay_s: 1.0}
