# ROS 2 support (issue 15): rosbag2 MCAP recordings read and written without a ROS 2
# installation. The CDR encoding and the ROS 2 message types dynobs needs (dynobs_ros2/cdr.*,
# ros2_messages*.*, ros2_schemas.*); no ROS 2 package is needed to build it.
add_library(dynobs_ros2 STATIC src/dynobs_ros2/cdr.cpp)
target_include_directories(dynobs_ros2 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dynobs_ros2 PUBLIC dynobs_io)
dynobs_target_options(dynobs_ros2)
