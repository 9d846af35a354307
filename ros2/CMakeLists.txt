# ROS 2 support (issue 15): rosbag2 MCAP recordings read and written without a ROS 2
# installation. The CDR encoding (dynobs_ros2/cdr.*, the schema-driven dump cdr_dump.*) and the
# ROS 2 message types dynobs needs (ros2_messages*.*, ros2_schemas.*); no ROS 2 package needed.
add_library(dynobs_ros2 STATIC
  src/dynobs_ros2/cdr.cpp
  src/dynobs_ros2/cdr_dump.cpp
  src/dynobs_ros2/ros2_messages.cpp
  src/dynobs_ros2/ros2_messages_common.cpp
  src/dynobs_ros2/ros2_messages_sensor.cpp
  src/dynobs_ros2/ros2_messages_nav.cpp
  src/dynobs_ros2/ros2_messages_viz.cpp
  src/dynobs_ros2/ros2_messages_dynobs.cpp
  src/dynobs_ros2/ros2_schemas.cpp)
target_include_directories(dynobs_ros2 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dynobs_ros2 PUBLIC dynobs_io)
dynobs_target_options(dynobs_ros2)
