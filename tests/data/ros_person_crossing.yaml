# The ROS node's test (tests/test_ros_node.cpp): a person crossing 3 m ahead of a standing
# robot, at 376x240 so that the node keeps up with the bag's real-time playback under CI load.
name: ros_person_crossing
description: robot standing; one person crosses 3 m ahead, from right to left
duration_s: 6
rig: {width: 376, height: 240}
world:
  - {type: room, min: [-2, -5], max: [9, 5]}
  - {type: pillar, centre: [6, -2], size_m: [0.4, 0.4]}
agents:
  - type: person
    height_m: 1.75
    path: {waypoints: [[3.0, -3.5], [3.0, 3.5]], speed_mps: 1.2, start_delay_s: 0.5}
