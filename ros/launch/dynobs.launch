<!-- dynobs_node beside a stereo camera driver (docs/ros.md).
     roslaunch ros/launch/dynobs.launch camera:=/stereo world_frame:=odom
     Topics read: $(arg camera)/left/image_rect, $(arg camera)/right/image_rect and their
     camera_info (or .../image_rect/compressed with compressed:=true). -->
<launch>
  <arg name="camera" default="/stereo"/>
  <!-- tf frame of the poses; empty: the node estimates them with its stereo odometry -->
  <arg name="world_frame" default=""/>
  <!-- a dynobs config file (config/README.md), loaded as the node's private parameters -->
  <arg name="config" default=""/>
  <arg name="compressed" default="false"/>
  <arg name="rectify" default="false"/>
  <arg name="image" default="image_rect"/>
  <arg name="rviz" default="false"/>

  <node pkg="dynobs" type="dynobs_node" name="dynobs" output="screen" required="true">
    <rosparam if="$(eval config != '')" command="load" file="$(arg config)"/>
    <param name="world_frame" value="$(arg world_frame)"/>
    <param name="compressed" value="$(arg compressed)"/>
    <param name="rectify" value="$(arg rectify)"/>
    <remap from="left/image_rect" to="$(arg camera)/left/$(arg image)"/>
    <remap from="right/image_rect" to="$(arg camera)/right/$(arg image)"/>
    <remap from="left/image_rect/compressed" to="$(arg camera)/left/$(arg image)/compressed"/>
    <remap from="right/image_rect/compressed" to="$(arg camera)/right/$(arg image)/compressed"/>
    <remap from="left/camera_info" to="$(arg camera)/left/camera_info"/>
    <remap from="right/camera_info" to="$(arg camera)/right/camera_info"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(dirname)/../rviz/dynobs.rviz"/>
</launch>
