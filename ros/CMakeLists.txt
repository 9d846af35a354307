# ROS 1 front end (issue 14, docs/ros.md): the dynobs_msgs messages, the conversions between
# ROS messages and the pipeline's types, bag input and output, and the node. Built only where
# Debian's ROS packages are installed (scripts/install-deps.sh installs them); the core never
# sees ROS. Included from the top-level CMakeLists in its own directory scope, because the
# catkin-generated package configs set variables (BUILD_SHARED_LIBS, CATKIN_*) of their own.

# The catkin-generated configs run Python scripts that need Debian's python3 and its modules,
# not another python3 that comes first on the PATH.
set(Python3_EXECUTABLE ${DYNOBS_ROS_PYTHON} CACHE FILEPATH "python3 of the ROS packages" FORCE)
set(PYTHON_EXECUTABLE ${DYNOBS_ROS_PYTHON} CACHE FILEPATH "python3 of the ROS packages" FORCE)
set(CATKIN_ENABLE_TESTING OFF CACHE BOOL "" FORCE)  # our tests are ours, not catkin's
foreach(pkg IN LISTS DYNOBS_ROS_PACKAGES)
  find_package(${pkg} REQUIRED)
  list(APPEND DYNOBS_ROS_INCLUDE_DIRS ${${pkg}_INCLUDE_DIRS})
  list(APPEND DYNOBS_ROS_LIBRARIES ${${pkg}_LIBRARIES})
endforeach()
list(REMOVE_DUPLICATES DYNOBS_ROS_INCLUDE_DIRS)

# dynobs_msgs: C++ headers generated with Debian's gencpp from ros/dynobs_msgs/msg/*.msg.
set(DYNOBS_MSG_NAMES TrackedObject TrackedObjectArray ImageBox ImageBoxArray)
set(DYNOBS_MSG_DIR ${CMAKE_CURRENT_SOURCE_DIR}/dynobs_msgs/msg)
set(DYNOBS_MSG_OUT ${CMAKE_BINARY_DIR}/generated/ros/dynobs_msgs)
set(DYNOBS_MSG_HEADERS)
foreach(name IN LISTS DYNOBS_MSG_NAMES)
  list(APPEND DYNOBS_MSG_FILES ${DYNOBS_MSG_DIR}/${name}.msg)
endforeach()
foreach(name IN LISTS DYNOBS_MSG_NAMES)
  add_custom_command(
    OUTPUT ${DYNOBS_MSG_OUT}/${name}.h
    COMMAND ${DYNOBS_ROS_PYTHON} ${GENCPP_BIN} ${DYNOBS_MSG_DIR}/${name}.msg
            -Idynobs_msgs:${DYNOBS_MSG_DIR} -Istd_msgs:${std_msgs_DIR}/../msg
            -Igeometry_msgs:${geometry_msgs_DIR}/../msg -p dynobs_msgs -o ${DYNOBS_MSG_OUT}
            -e ${GENCPP_TEMPLATE_DIR}
    DEPENDS ${DYNOBS_MSG_FILES} ${GENCPP_BIN}
    COMMENT "gencpp: dynobs_msgs/${name}"
    VERBATIM)
  list(APPEND DYNOBS_MSG_HEADERS ${DYNOBS_MSG_OUT}/${name}.h)
endforeach()
add_custom_target(dynobs_msgs_generate DEPENDS ${DYNOBS_MSG_HEADERS})
add_library(dynobs_msgs INTERFACE)
add_dependencies(dynobs_msgs dynobs_msgs_generate)
target_include_directories(dynobs_msgs INTERFACE ${CMAKE_BINARY_DIR}/generated/ros)

# Conversions, bag input and output: used by the node and by the CLI (`dynobs run X.bag`).
add_library(dynobs_ros STATIC
  src/dynobs_ros/conversions.cpp
  src/dynobs_ros/result_messages.cpp
  src/dynobs_ros/node_params.cpp)
target_include_directories(dynobs_ros PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(dynobs_ros SYSTEM PUBLIC ${DYNOBS_ROS_INCLUDE_DIRS})
target_link_libraries(dynobs_ros PUBLIC dynobs_msgs dynobs_pipeline dynobs_io dynobs_messages
                                        dynobs_config opencv_imgcodecs ${DYNOBS_ROS_LIBRARIES}
                                 PRIVATE yaml-cpp)
dynobs_target_options(dynobs_ros)

# Bags (docs/ros.md, "Bags"): BagStream plays a bag as a dataset (`dynobs run X.bag`), the bag
# writers write a rendered scenario (`dynobs sim --bag`) and a run's results (`--out-bag`).
target_sources(dynobs_ros PRIVATE
  src/dynobs_ros/bag_check.cpp
  src/dynobs_ros/bag_contents.cpp
  src/dynobs_ros/bag_file.cpp
  src/dynobs_ros/bag_poses.cpp
  src/dynobs_ros/bag_stream.cpp
  src/dynobs_ros/bag_writer.cpp
  src/dynobs_ros/results_bag.cpp)

# The node (docs/ros.md). front_end.cpp: the process-wide settings the CLI makes too.
add_executable(dynobs_node apps/dynobs_node.cpp ${PROJECT_SOURCE_DIR}/apps/front_end.cpp)
target_link_libraries(dynobs_node PRIVATE dynobs_ros)
dynobs_target_options(dynobs_node)
set_target_properties(dynobs_node PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
