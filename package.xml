<?xml version="1.0"?>
<!-- For ROS 1 tools only: with this folder on ROS_PACKAGE_PATH, roslaunch and rosrun find
     dynobs_node (in build/) as package "dynobs" (docs/ros.md). The build is plain CMake. -->
<package format="2">
  <name>dynobs</name>
  <version>0.1.0</version>
  <description>Dynamic obstacle detection and tracking from one stereo camera.</description>
  <maintainer email="dynobs@localhost">dynobs</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>tf2_ros</depend>
  <depend>message_filters</depend>
  <depend>cv_bridge</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>dynobs_msgs</depend>
</package>
