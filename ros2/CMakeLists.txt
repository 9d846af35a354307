# ROS 2 front end (issue 15): rosbag2 recordings in MCAP, read and written without ROS 2 or an
# MCAP library. dynobs_ros2: the MCAP container (mcap_*), from its public specification, on
# liblz4 and libzstd (Debian: liblz4-dev, libzstd-dev); the CDR encoding (cdr.*, the
# schema-driven dump cdr_dump.*) and the ROS 2 message types dynobs needs (ros2_messages*.*,
# ros2_schemas.*). Included from the top-level CMakeLists where both are found (DYNOBS_HAVE_MCAP).
add_library(dynobs_ros2 STATIC
  src/dynobs_ros2/mcap_format.cpp
  src/dynobs_ros2/mcap_compression.cpp
  src/dynobs_ros2/mcap_source.cpp
  src/dynobs_ros2/mcap_writer.cpp
  src/dynobs_ros2/mcap_reader.cpp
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
target_link_libraries(dynobs_ros2 PUBLIC dynobs_io PRIVATE PkgConfig::DYNOBS_LZ4
                                                          PkgConfig::DYNOBS_ZSTD)
dynobs_target_options(dynobs_ros2)
