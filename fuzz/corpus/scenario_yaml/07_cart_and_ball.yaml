# 7. Generic dynamic objects, no people: a pushed cart, a rolling ball and a dog-sized box.
name: 07_cart_and_ball
description: standing robot; a 0.9 x 0.6 x 1.0 m cart, a 0.3 m rolling ball and a dog-sized box cross
duration_s: 12
world:
  - {type: room, min: [-2, -5], max: [10, 5]}
  - {type: pillar, centre: [7, 2], size_m: [0.4, 0.4]}
agents:
  - type: object
    height_m: 1.0
    footprint_m: [0.9, 0.6]
    path: {waypoints: [[3.5, -4], [3.5, 4]], speed_mps: 0.8, start_delay_s: 0.5}
  - type: object
    shape: sphere
    height_m: 0.3
    path: {waypoints: [[2.5, 4], [2.5, -4]], speed_mps: 1.5, start_delay_s: 3.0}
  - type: object
    height_m: 0.5
    footprint_m: [0.7, 0.3]
    path: {waypoints: [[6, -4], [2, 3]], speed_mps: 1.2, start_delay_s: 5.0}
