find_package(GTest REQUIRED)
include(GoogleTest)

# The renderings that several test processes read (test_data.hpp): ctest renders each once
# into test-data/NAME (the fixture setup TestData.Render.NAME) and checks after the tests that
# read it that none changed it (the fixture cleanup TestData.Unchanged.NAME).
set(DYNOBS_TEST_DATA_DIR "${CMAKE_BINARY_DIR}/test-data")
add_executable(dynobs_test_data test_data_tool.cpp)
target_link_libraries(dynobs_test_data PRIVATE dynobs_sim_io)
target_compile_definitions(dynobs_test_data PRIVATE
  DYNOBS_TEST_DATA_DIR="${DYNOBS_TEST_DATA_DIR}"
  DYNOBS_TEST_DATA_TOOL="$<TARGET_FILE:dynobs_test_data>")
dynobs_target_options(dynobs_test_data)
foreach(data cli crossing_376x240 end_to_end_3)
  add_test(NAME TestData.Render.${data} COMMAND dynobs_test_data render ${data})
  add_test(NAME TestData.Unchanged.${data} COMMAND dynobs_test_data check ${data})
  set_tests_properties(TestData.Render.${data} PROPERTIES FIXTURES_SETUP test_data_${data})
  set_tests_properties(TestData.Unchanged.${data} PROPERTIES FIXTURES_CLEANUP test_data_${data})
endforeach()

# What every test file is compiled with (and the precompiled header below, which must match).
function(dynobs_test_file_options name)
  target_compile_definitions(${name} PRIVATE
    DYNOBS_CLI="$<TARGET_FILE:dynobs>"
    DYNOBS_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    DYNOBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DYNOBS_TEST_DATA_DIR="${DYNOBS_TEST_DATA_DIR}"
    DYNOBS_TEST_DATA_TOOL="$<TARGET_FILE:dynobs_test_data>")
  dynobs_target_options(${name})
  # The test's own file at -O1 whatever the build type: the code under test, where the tests
  # spend their time, is in the libraries, built as configured; -O3 on gtest's scaffolding cost
  # a third of each test file's compile time (test_cost_grid.cpp 15.0 s at -O3, 9.5 s at -O1).
  target_compile_options(${name} PRIVATE -O1)
endfunction()

# The headers that (nearly) every test file includes, parsed once: gtest, Eigen, OpenCV's core
# and the standard library's, precompiled in dynobs_test_pch and reused by each test (REUSE_FROM:
# the same compile options). They cost 1.3 s of the 3-5 s of a test file (test_tracker.cpp 3.2 s
# alone, 1.9 s with the header; g++ -O1). A test file includes them itself all the same.
add_library(dynobs_test_pch OBJECT test_pch.cpp)
# dynobs_core for its Eigen definitions (EIGEN_MAX_ALIGN_BYTES under the sanitizers): the
# header is compiled with what every test gets from the libraries it links.
target_link_libraries(dynobs_test_pch PRIVATE GTest::gtest dynobs_core opencv_core)
target_precompile_headers(dynobs_test_pch PRIVATE
  <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry> <opencv2/core.hpp> <algorithm> <cmath>
  <cstdint> <filesystem> <functional> <map> <memory> <optional> <set> <sstream> <string>
  <vector>)
dynobs_test_file_options(dynobs_test_pch)

# The whole binary as one ctest test (DYNOBS_TESTS_PER_BINARY): gtest prints only what failed;
# GTEST_FILTER in the environment selects tests, as scripts/sanitize.sh does.
function(dynobs_binary_test name)
  add_test(NAME ${name} COMMAND ${name} --gtest_brief=1)
  if(ARGN)
    set_tests_properties(${name} PROPERTIES ${ARGN})
  endif()
endfunction()

# One ctest test per gtest test, or, with DYNOBS_TESTS_PER_BINARY, one per test binary. The
# sanitizer runs use the latter (scripts/sanitize.sh): an instrumented test process takes about
# 0.25 s to start (ASan's shadow memory, the libraries' relocations), and the ASan run started
# 1,035 of them; `make test` keeps one per test, where a skipped test is reported as skipped.
option(DYNOBS_TESTS_PER_BINARY "One ctest test per test binary (the sanitizer runs)" OFF)

# One test binary per module, test_<module>.cpp mirroring src/dynobs/, linking only the
# targets whose headers it includes: dynobs_test(NAME TARGET... [DATA NAME] [COST SECONDS]
# [BINARY_COST SECONDS] [ENVIRONMENT VAR=VALUE]), DATA the shared rendering its tests read
# (each then requires that fixture and fails without it), COST what ctest schedules by before
# it has timed a run (CTestCostData.txt): the longest tests first, so that the others fill the
# other cores beside them, even on a fresh clone. BINARY_COST is the whole binary's, with
# DYNOBS_TESTS_PER_BINARY (seconds under ASan, where it is used).
function(dynobs_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "DATA;COST;BINARY_COST;ENVIRONMENT" "")
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${arg_UNPARSED_ARGUMENTS} GTest::gtest GTest::gtest_main
                                        dynobs_core opencv_core)
  dynobs_test_file_options(${name})
  target_precompile_headers(${name} REUSE_FROM dynobs_test_pch)
  set(properties)
  if(arg_DATA)
    add_dependencies(${name} dynobs_test_data)
    list(APPEND properties FIXTURES_REQUIRED test_data_${arg_DATA}
                           ENVIRONMENT DYNOBS_TEST_DATA_REQUIRED=1)
  endif()
  if(arg_ENVIRONMENT)
    if(arg_DATA)
      message(FATAL_ERROR "dynobs_test(${name}): DATA sets the environment, ENVIRONMENT too")
    endif()
    list(APPEND properties ENVIRONMENT ${arg_ENVIRONMENT})
  endif()
  if(DYNOBS_TESTS_PER_BINARY)
    if(arg_BINARY_COST)
      list(APPEND properties COST ${arg_BINARY_COST})
    endif()
    dynobs_binary_test(${name} ${properties})
    return()
  endif()
  if(arg_COST)
    list(APPEND properties COST ${arg_COST})
  endif()
  if(properties)
    set(properties PROPERTIES ${properties})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 ${properties})
endfunction()

# core/
foreach(name test_types test_point_grid test_stereo test_point_cloud test_filters test_dbscan
             test_box_association test_tracker test_ground_position test_kalman test_motion
             test_motion_classifier
             test_class_history test_voting_history test_cost_grid test_rolling_window
             test_box_tracker
             test_people_fusion test_input_health test_feature_tracker test_stereo_odometry)
  dynobs_test(${name} dynobs_core)
endforeach()
dynobs_test(test_wls_filter dynobs_core dynobs_sim)
dynobs_test(test_sgm_matcher dynobs_core dynobs_sim)
# pipeline/, on simulated scenes
dynobs_test(test_timing dynobs_pipeline)
dynobs_test(test_track_states dynobs_pipeline)
dynobs_test(test_frame_mailbox dynobs_pipeline)
dynobs_test(test_worker_thread dynobs_pipeline)
dynobs_test(test_pipeline dynobs_pipeline dynobs_sim DATA end_to_end_3 BINARY_COST 32)
dynobs_test(test_pipelined_runner dynobs_pipeline dynobs_sim DATA end_to_end_3)
dynobs_test(test_end_to_end dynobs_pipeline dynobs_sim)
dynobs_test(test_pipeline_odometry dynobs_pipeline dynobs_sim)
dynobs_test(test_rolling_grid dynobs_pipeline dynobs_sim_io)  # a 110 m drive, 6-10 s
# sim/, eval/, detectors/
dynobs_test(test_sim dynobs_sim BINARY_COST 23)
dynobs_test(test_simulated_detector dynobs_sim)
foreach(name test_clear_mot test_cloud_metrics test_run_metrics test_trajectory_metrics)
  dynobs_test(${name} dynobs_eval)
endforeach()
dynobs_test(test_people_detector dynobs_detectors dynobs_io opencv_imgcodecs)
# io/, config/, viz/
foreach(name test_calibration test_poses test_mot_csv test_detections_csv)
  dynobs_test(${name} dynobs_io)
endforeach()
dynobs_test(test_dataset dynobs_io opencv_imgcodecs)
dynobs_test(test_yaml_file dynobs_io yaml-cpp)
dynobs_test(test_input_limits dynobs_io)
dynobs_test(test_writers dynobs_io yaml-cpp)
dynobs_test(test_output_folder dynobs_io)
dynobs_test(test_tf_buffer dynobs_io)
dynobs_test(test_stereo_pairing dynobs_io)
dynobs_test(test_stereo_recording dynobs_io opencv_imgcodecs)
dynobs_test(test_number_text dynobs_io)
dynobs_test(test_config_yaml dynobs_config dynobs_io)
dynobs_test(test_real_pipeline dynobs_config dynobs_io opencv_calib3d)
dynobs_test(test_visualization dynobs_viz)
dynobs_test(test_track_plot dynobs_viz)
# report/, sim_io/
dynobs_test(test_eval_io dynobs_report opencv_imgcodecs)
dynobs_test(test_disparity_metrics dynobs_eval dynobs_report opencv_imgcodecs)
dynobs_test(test_run_clouds dynobs_report)
dynobs_test(test_eval_report dynobs_report yaml-cpp)
dynobs_test(test_suite_report dynobs_report)
dynobs_test(test_process_memory dynobs_report)
dynobs_test(test_frame_sample dynobs_report)
dynobs_test(test_scenario_yaml dynobs_sim_io dynobs_io)
dynobs_test(test_sim_writer dynobs_sim_io dynobs_io opencv_imgcodecs)
# faults/
dynobs_test(test_dataset_faults dynobs_faults dynobs_io opencv_imgcodecs)
# the program, run as a user does
dynobs_test(test_cli dynobs_sim_io opencv_imgcodecs DATA cli BINARY_COST 66)
dynobs_test(test_cli_bench BINARY_COST 83)
# The CLI's parser (apps/args.hpp, header-only).
dynobs_test(test_cli_args dynobs_io)
target_include_directories(test_cli_args PRIVATE ${PROJECT_SOURCE_DIR}/apps)
dynobs_test(test_cli_output dynobs_sim_io opencv_imgcodecs yaml-cpp DATA crossing_376x240
            BINARY_COST 41)
dynobs_test(test_cli_faults dynobs_sim_io DATA crossing_376x240 BINARY_COST 26)
dynobs_test(test_cli_odometry dynobs_sim_io BINARY_COST 28)
foreach(name test_cli test_cli_bench test_cli_output test_cli_faults test_cli_odometry)
  add_dependencies(${name} dynobs)
endforeach()
# ROS 1 (issue 14): the conversions and parameters, the node with its own roscore.
if(DYNOBS_HAVE_ROS)
  dynobs_test(test_ros_conversions dynobs_ros)
  # roscore, the node and rosbag play in a network namespace of the test's own (ros_netns.sh).
  add_executable(test_ros_node test_ros_node.cpp)
  target_link_libraries(test_ros_node PRIVATE dynobs_ros dynobs_report GTest::gtest
                                              GTest::gtest_main)
  target_compile_definitions(test_ros_node PRIVATE
    DYNOBS_CLI="$<TARGET_FILE:dynobs>" DYNOBS_NODE="$<TARGET_FILE:dynobs_node>"
    DYNOBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  dynobs_target_options(test_ros_node)
  add_dependencies(test_ros_node dynobs dynobs_node)
  add_test(NAME RosNode.PlaysABagAndPublishesThePersonAsADynamicTrackOnItsPath
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ros_netns.sh $<TARGET_FILE:test_ros_node>)
  set_tests_properties(RosNode.PlaysABagAndPublishesThePersonAsADynamicTrackOnItsPath
                       PROPERTIES TIMEOUT 300 COST 80)
endif()

# The whole suite against tests/golden/results.json, one test per scenario: refactors change no
# output (20-60 s each, the longest tests: ctest starts them first). glibc's malloc asks for
# transparent huge pages for its mappings (where the kernel grants them on request): `dynobs`
# maps its 128 kB-and-larger blocks afresh each frame (apps/front_end.hpp), and faulting them in
# 4 kB at a time was a sixth of a scenario's CPU time (docs/RELIABILITY.md, "CI time"). An
# allocator setting: the results are the same bytes.
dynobs_test(test_suite_golden COST 45 ENVIRONMENT GLIBC_TUNABLES=glibc.malloc.hugetlb=1)
add_dependencies(test_suite_golden dynobs)

# PCL baseline (issue 6): dynobs vs PCL on the same frame. Without PCL the same test binary
# holds one test that skips, saying so, so that the comparison never vanishes silently.
if(DYNOBS_HAVE_PCL)
  add_executable(test_pcl_baseline test_pcl_baseline.cpp)
  target_link_libraries(test_pcl_baseline PRIVATE dynobs_pcl_baseline dynobs_sim GTest::gtest
                                                  GTest::gtest_main)
else()
  add_executable(test_pcl_baseline test_pcl_baseline_missing.cpp)
  target_link_libraries(test_pcl_baseline PRIVATE GTest::gtest GTest::gtest_main)
endif()
dynobs_target_options(test_pcl_baseline)
if(DYNOBS_TESTS_PER_BINARY)
  dynobs_binary_test(test_pcl_baseline COST 25)
else()
  gtest_discover_tests(test_pcl_baseline DISCOVERY_TIMEOUT 60)
endif()

# ROS 2 (issue 15, ros2/): the MCAP container, CDR and the ROS 2 messages (dynobs_ros2, built
# where liblz4 and libzstd are: DYNOBS_HAVE_MCAP).
if(DYNOBS_HAVE_MCAP)
  foreach(name test_mcap test_cdr test_ros2_messages)
    dynobs_test(${name} dynobs_ros2)
  endforeach()
  # Reading a ROS 2 recording (docs/ros2.md): McapStream, and `dynobs run` on the reference
  # tooling's recordings (tools/ros2-reference; skipped, saying why, without node).
  dynobs_test(test_mcap_stream dynobs_ros2 opencv_imgcodecs)
  dynobs_test(test_cli_mcap Eigen3::Eigen)  # crossing_scenario.hpp reads the ground truth with Eigen
  add_dependencies(test_cli_mcap dynobs)
endif()

# Bags (issue 14, docs/ros.md "Bags"): built where the ROS 1 packages are (DYNOBS_HAVE_ROS).
if(DYNOBS_HAVE_ROS)
  dynobs_test(test_bag_stream dynobs_ros)
  dynobs_test(test_cli_bags dynobs_ros BINARY_COST 74)
  dynobs_test(test_cli_bag_faults dynobs_ros BINARY_COST 36)
  foreach(name test_cli_bags test_cli_bag_faults)
    add_dependencies(${name} dynobs)
  endforeach()
endif()

# What the ROS 1 and ROS 2 front ends publish (issue 15): the content shared by both, free of ROS.
dynobs_test(test_result_content dynobs_messages)
# The ROS 2 recordings and results that dynobs writes (dynobs_ros2_output, docs/ros2.md).
# `dynobs sim --mcap`, `dynobs run --out-mcap` and `--out-foxglove` as a user runs them, read back
# and checked by tools/ros2-reference (those tests skip, saying why, without node or its
# node_modules).
if(DYNOBS_HAVE_MCAP)
  dynobs_test(test_ros2_output dynobs_ros2_output)
  dynobs_test(test_cli_mcap_out dynobs_ros2 BINARY_COST 45)
  add_dependencies(test_cli_mcap_out dynobs)
endif()
# Foxglove live view (issue 15, foxglove/): the protocol's encoding and the server over loopback.
if(DYNOBS_HAVE_FOXGLOVE)
  dynobs_test(test_foxglove_server dynobs_foxglove dynobs_websocketpp nlohmann_json::nlohmann_json)
  # `dynobs run --foxglove` with the protocol's reference client (tools/ros2-reference).
  if(DYNOBS_HAVE_MCAP)
    dynobs_test(test_cli_foxglove nlohmann_json::nlohmann_json Eigen3::Eigen)
    add_dependencies(test_cli_foxglove dynobs)
  endif()
endif()
