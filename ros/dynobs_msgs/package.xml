<?xml version="1.0"?>
<package format="2">
  <name>dynobs_msgs</name>
  <version>0.1.0</version>
  <description>Messages of dynobs: the tracked objects of a stereo frame.</description>
  <maintainer email="dynobs@localhost">dynobs</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
