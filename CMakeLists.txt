cmake_minimum_required(VERSION 3.16)
project(dynobs VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DYNOBS_BUILD_TESTS "Build the unit and end-to-end tests" ON)
option(DYNOBS_BUILD_BENCH "Build the Google Benchmark micro-benchmarks (bench/)" OFF)
option(DYNOBS_USE_ASAN "Build with AddressSanitizer and UBSan" OFF)
option(DYNOBS_USE_TSAN "Build with ThreadSanitizer" OFF)
if(DYNOBS_USE_ASAN AND DYNOBS_USE_TSAN)
  message(FATAL_ERROR "DYNOBS_USE_ASAN and DYNOBS_USE_TSAN exclude each other: one build each")
endif()
option(DYNOBS_BUILD_FUZZERS "Build the libFuzzer harnesses (fuzz/; clang only, with ASan+UBSan)" OFF)
if(DYNOBS_BUILD_FUZZERS AND DYNOBS_USE_TSAN)
  message(FATAL_ERROR "DYNOBS_BUILD_FUZZERS (ASan) and DYNOBS_USE_TSAN exclude each other")
endif()

include(cmake/CompilerOptions.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d imgcodecs videoio ximgproc dnn
             objdetect)
find_package(nanoflann REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

# Core: algorithms over plain types. No file I/O, no YAML, no PCL, no OpenCV dnn or objdetect.
add_library(dynobs_core STATIC
  src/dynobs/core/types.cpp
  src/dynobs/core/point_grid.cpp
  src/dynobs/core/stereo.cpp
  src/dynobs/core/wls_filter.cpp
  src/dynobs/core/sgm_matcher.cpp
  src/dynobs/core/sgm_rows.cpp
  src/dynobs/core/sgm_scalar.cpp
  src/dynobs/core/sgm_simd.cpp
  src/dynobs/core/point_cloud.cpp
  src/dynobs/core/filters.cpp
  src/dynobs/core/dbscan.cpp
  src/dynobs/core/box_association.cpp
  src/dynobs/core/tracker.cpp
  src/dynobs/core/ground_position.cpp
  src/dynobs/core/kalman.cpp
  src/dynobs/core/motion.cpp
  src/dynobs/core/motion_classifier.cpp
  src/dynobs/core/occlusion.cpp
  src/dynobs/core/class_history.cpp
  src/dynobs/core/voting_history.cpp
  src/dynobs/core/cost_grid.cpp
  src/dynobs/core/rolling_window.cpp
  src/dynobs/core/people_detector.cpp
  src/dynobs/core/box_tracker.cpp
  src/dynobs/core/people_fusion.cpp
  src/dynobs/core/input_health.cpp
  src/dynobs/core/pose_track.cpp
  src/dynobs/core/feature_tracker.cpp
  src/dynobs/core/stereo_odometry.cpp)
target_link_libraries(dynobs_core PUBLIC Eigen3::Eigen opencv_core opencv_imgproc opencv_calib3d
                                         opencv_ximgproc opencv_video opencv_features2d)
dynobs_target_options(dynobs_core)
# sgm_simd.cpp once more with 256-bit vectors, chosen at run time where the CPU has AVX2
# (cv::checkHardwareSupport, sgm_matcher.cpp); the default build stays at the baseline ISA.
# Outside OpenCV's own build its universal intrinsics see SSE2 only, so the ISA macros that
# OpenCV's dispatcher would set are set here (CV_CPU_DISPATCH_MODE: their own namespace).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_library(dynobs_sgm_avx2 OBJECT src/dynobs/core/sgm_simd.cpp)
  target_link_libraries(dynobs_sgm_avx2 PRIVATE opencv_core)
  dynobs_target_options(dynobs_sgm_avx2)
  target_compile_options(dynobs_sgm_avx2 PRIVATE -mavx2 -mfma -mpopcnt -msse4.2)
  target_compile_definitions(dynobs_sgm_avx2 PRIVATE
    DYNOBS_SGM_SIMD_TABLE=Avx2SimdKernels CV_CPU_DISPATCH_MODE=AVX2 CV_AVX2=1 CV_AVX=1 CV_SSE3=1
    CV_SSSE3=1 CV_SSE4_1=1 CV_SSE4_2=1 CV_POPCNT=1 CV_FMA3=1)
  target_sources(dynobs_core PRIVATE $<TARGET_OBJECTS:dynobs_sgm_avx2>)
  target_compile_definitions(dynobs_core PRIVATE DYNOBS_HAVE_SGM_AVX2)
endif()

# Detectors: the concrete people detectors, on OpenCV dnn networks and OpenCV's HOG.
add_library(dynobs_detectors STATIC
  src/dynobs/detectors/dnn_detectors.cpp
  src/dynobs/detectors/hog_detector.cpp)
target_link_libraries(dynobs_detectors PUBLIC dynobs_core opencv_dnn opencv_objdetect)
dynobs_target_options(dynobs_detectors)

# Pipeline: composes the core modules.
add_library(dynobs_pipeline STATIC
  src/dynobs/pipeline/pipeline.cpp
  src/dynobs/pipeline/track_states.cpp
  src/dynobs/pipeline/timing.cpp
  src/dynobs/pipeline/pipelined_runner.cpp
  src/dynobs/pipeline/worker_thread.cpp
  src/dynobs/pipeline/cost_grid_input.cpp)
target_link_libraries(dynobs_pipeline PUBLIC dynobs_core Threads::Threads)
dynobs_target_options(dynobs_pipeline)

# Evaluation: pure metrics over plain types (no I/O).
add_library(dynobs_eval STATIC
  src/dynobs/eval/clear_mot.cpp
  src/dynobs/eval/cloud_metrics.cpp
  src/dynobs/eval/disparity_metrics.cpp
  src/dynobs/eval/run_metrics.cpp
  src/dynobs/eval/trajectory_metrics.cpp)
target_link_libraries(dynobs_eval PUBLIC dynobs_core PRIVATE nanoflann::nanoflann)
dynobs_target_options(dynobs_eval)

# Simulator: renders stereo sequences with ground truth (no file I/O).
add_library(dynobs_sim STATIC
  src/dynobs/sim/scene.cpp
  src/dynobs/sim/motion.cpp
  src/dynobs/sim/renderer.cpp
  src/dynobs/sim/simulator.cpp
  src/dynobs/sim/body.cpp
  src/dynobs/sim/world.cpp
  src/dynobs/sim/simulated_detector.cpp)
target_link_libraries(dynobs_sim PUBLIC dynobs_core opencv_core)
dynobs_target_options(dynobs_sim)

# I/O: the file formats. Datasets (images, calib.yaml, poses), CSV (detections, MOT, the
# ground-truth header), PLY, the result writers, and the detector factory that loads model files.
# yaml-cpp here for calib.yaml and the one YAML loader of every reader (io/yaml_file.*).
add_library(dynobs_io STATIC
  src/dynobs/io/dataset.cpp
  src/dynobs/io/image_file.cpp
  src/dynobs/io/calibration.cpp
  src/dynobs/io/poses.cpp
  src/dynobs/io/writers.cpp
  src/dynobs/io/output_folder.cpp
  src/dynobs/io/ply_reader.cpp
  src/dynobs/io/mot_csv.cpp
  src/dynobs/io/detections_csv.cpp
  src/dynobs/io/detector_factory.cpp
  src/dynobs/io/yaml_file.cpp
  src/dynobs/io/stereo_recording.cpp
  src/dynobs/io/stereo_camera_model.cpp
  src/dynobs/io/image_decode.cpp
  src/dynobs/io/tf_buffer.cpp)
target_link_libraries(dynobs_io PUBLIC dynobs_pipeline dynobs_eval
                                PRIVATE dynobs_detectors yaml-cpp opencv_imgcodecs)
dynobs_target_options(dynobs_io)

# Config: YAML <-> PipelineConfig and the table of keys.
# Each key's description and unit are its field's comment in the config struct's header,
# extracted at build time (cmake/ConfigDocs.cmake): a field is documented once.
file(GLOB DYNOBS_CONFIG_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/dynobs/core/*.hpp)
list(APPEND DYNOBS_CONFIG_HEADERS ${PROJECT_SOURCE_DIR}/src/dynobs/pipeline/pipeline.hpp)
set(DYNOBS_CONFIG_DOCS ${CMAKE_BINARY_DIR}/generated/config_docs.inc)
add_custom_command(
  OUTPUT ${DYNOBS_CONFIG_DOCS}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${DYNOBS_CONFIG_DOCS} "-DHEADERS=${DYNOBS_CONFIG_HEADERS}"
          -P ${PROJECT_SOURCE_DIR}/cmake/ConfigDocs.cmake
  DEPENDS ${DYNOBS_CONFIG_HEADERS} ${PROJECT_SOURCE_DIR}/cmake/ConfigDocs.cmake
  COMMENT "Config key documentation from the config structs' comments"
  VERBATIM)
add_library(dynobs_config STATIC
  src/dynobs/config/config_yaml.cpp
  src/dynobs/config/config_keys.cpp
  ${DYNOBS_CONFIG_DOCS})
target_link_libraries(dynobs_config PUBLIC dynobs_pipeline PRIVATE dynobs_io yaml-cpp)
target_include_directories(dynobs_config PRIVATE ${CMAKE_BINARY_DIR}/generated)
dynobs_target_options(dynobs_config)

# Pictures: the image overlay, the bird's-eye view, the track plot and the class palette.
add_library(dynobs_viz STATIC
  src/dynobs/viz/visualization.cpp
  src/dynobs/viz/birds_eye.cpp
  src/dynobs/viz/track_plot.cpp)
target_link_libraries(dynobs_viz PUBLIC dynobs_pipeline dynobs_eval opencv_videoio
                                 PRIVATE dynobs_io)
dynobs_target_options(dynobs_viz)

# What the ROS 1 and ROS 2 front ends publish (issue 15): the results and the stereo recordings'
# content, free of ROS; ros/ and ros2/ fill their own message types from it (message_fill.hpp).
add_library(dynobs_messages STATIC
  src/dynobs/messages/result_content.cpp
  src/dynobs/messages/result_markers.cpp
  src/dynobs/messages/stereo_content.cpp)
target_link_libraries(dynobs_messages PUBLIC dynobs_viz PRIVATE dynobs_io opencv_imgcodecs)
dynobs_target_options(dynobs_messages)

# Reports: what a run writes, the evaluation of a run folder and its reports, the scored suite.
add_library(dynobs_report STATIC
  src/dynobs/report/run_dataset.cpp
  src/dynobs/report/run_recorder.cpp
  src/dynobs/report/run_clouds.cpp
  src/dynobs/report/eval_io.cpp
  src/dynobs/report/eval_report.cpp
  src/dynobs/report/run_evaluator.cpp
  src/dynobs/report/suite_report.cpp
  src/dynobs/report/suite_markdown.cpp
  src/dynobs/report/suite_bench.cpp
  src/dynobs/report/suite_timing.cpp
  src/dynobs/report/process_memory.cpp)
target_link_libraries(dynobs_report PUBLIC dynobs_io dynobs_viz PRIVATE opencv_imgcodecs)
dynobs_target_options(dynobs_report)

# Simulator files: the dataset writer with ground truth and the scenario loader (YAML).
add_library(dynobs_sim_io STATIC
  src/dynobs/sim_io/sim_writer.cpp
  src/dynobs/sim_io/pose_noise.cpp
  src/dynobs/sim_io/scenario_yaml.cpp
  src/dynobs/sim_io/scenario_suite.cpp)
target_link_libraries(dynobs_sim_io PUBLIC dynobs_sim PRIVATE dynobs_io yaml-cpp opencv_imgcodecs)
dynobs_target_options(dynobs_sim_io)

# Faults (issue 12): a clean dataset rewritten with one fault of camera, pairing, clock or pose.
add_library(dynobs_faults STATIC src/dynobs/faults/dataset_faults.cpp)
target_link_libraries(dynobs_faults PUBLIC Eigen3::Eigen PRIVATE dynobs_io opencv_imgcodecs)
dynobs_target_options(dynobs_faults)

# `dynobs demo` runs one scenario of the suite, embedded in the program.
set(DYNOBS_DEMO_SCENARIO scenarios/02_corridor_approach_overtake.yaml)
file(READ ${PROJECT_SOURCE_DIR}/${DYNOBS_DEMO_SCENARIO} DYNOBS_DEMO_SCENARIO_YAML)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${DYNOBS_DEMO_SCENARIO})
configure_file(cmake/demo_scenario.hpp.in ${CMAKE_BINARY_DIR}/generated/demo_scenario.hpp @ONLY)

add_executable(dynobs
  apps/dynobs.cpp
  apps/commands.cpp
  apps/command_specs.cpp
  apps/eval_commands.cpp
  apps/eval_run_commands.cpp
  apps/detect_command.cpp
  apps/sim_command.cpp
  apps/bench_command.cpp
  apps/fault_command.cpp
  apps/front_end.cpp
  apps/bag_io.cpp
  apps/mcap_output.cpp
  apps/foxglove_live.cpp)
target_link_libraries(dynobs PRIVATE dynobs_report dynobs_config dynobs_sim_io dynobs_io
                                     dynobs_faults dynobs_messages)
target_include_directories(dynobs PRIVATE ${CMAKE_BINARY_DIR}/generated)
dynobs_target_options(dynobs)
set_target_properties(dynobs PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# PCL baseline (issue 6): the core's filters, DBSCAN and voting search on PCL, for a
# side-by-side comparison (src/dynobs/baseline/). Optional: built only where PCL is installed
# (Debian: libpcl-dev); DYNOBS_HAVE_PCL tells tests/ and bench/.
find_package(PCL 1.13 QUIET COMPONENTS common kdtree search filters)
if(PCL_FOUND)
  set(DYNOBS_HAVE_PCL ON)
  add_library(dynobs_pcl_baseline STATIC src/dynobs/baseline/pcl_core.cpp
                                         src/dynobs/baseline/core_comparison.cpp)
  target_link_libraries(dynobs_pcl_baseline PUBLIC dynobs_core dynobs_report
                                            PRIVATE pcl_common pcl_kdtree pcl_search pcl_filters)
  dynobs_target_options(dynobs_pcl_baseline)
  # Debian's PCL is built for baseline x86-64. With AVX flags (-march=native, x86-64-v3...)
  # Eigen would align to 32 bytes with its own aligned malloc, and PCL's libraries free() such
  # memory: the test segfaults. The fix goes on dynobs_core PUBLIC so that every target shares
  # one Eigen ABI (layouts of structs with Eigen members must agree across libraries).
  include(CheckCXXSourceCompiles)
  string(TOUPPER "${CMAKE_BUILD_TYPE}" _dynobs_build_type)
  set(CMAKE_REQUIRED_FLAGS "${CMAKE_CXX_FLAGS_${_dynobs_build_type}}")
  set(CMAKE_REQUIRED_QUIET ON)
  unset(DYNOBS_CXX_HAS_AVX CACHE)  # checked at every configure: the flags may have changed
  check_cxx_source_compiles("#ifndef __AVX__\n#error no AVX\n#endif\nint main() { return 0; }"
                            DYNOBS_CXX_HAS_AVX)
  unset(CMAKE_REQUIRED_FLAGS)
  unset(CMAKE_REQUIRED_QUIET)
  # Under AddressSanitizer, Eigen turns its glibc shortcut off (__SANITIZE_ADDRESS__) and frees
  # with its own aligned free what PCL's uninstrumented libraries malloc'ed: a heap overflow.
  # ASan's malloc aligns to 16 bytes on x86-64 as glibc's does, so the shortcut holds there too.
  if(DYNOBS_CXX_HAS_AVX OR DYNOBS_USE_ASAN OR DYNOBS_BUILD_FUZZERS)
    target_compile_definitions(dynobs_core PUBLIC EIGEN_MAX_ALIGN_BYTES=16
                                                  EIGEN_MALLOC_ALREADY_ALIGNED=1)
  endif()
else()
  set(DYNOBS_HAVE_PCL OFF)
  message(STATUS "PCL 1.13 not found: the PCL baseline (dynobs_pcl_baseline) is not built")
endif()
if(DYNOBS_HAVE_PCL)
  target_link_libraries(dynobs PRIVATE dynobs_pcl_baseline)
  target_compile_definitions(dynobs PRIVATE DYNOBS_HAVE_PCL=1)
endif()
# End of PCL baseline (issue 6).

# ROS 1 front end (issue 14, ros/): the node, bag input and output. Built where Debian's ROS
# packages are installed; DYNOBS_HAVE_ROS tells the CLI and tests/.
option(DYNOBS_BUILD_ROS "Build the ROS 1 node and bag support where the ROS packages are found" ON)
set(DYNOBS_ROS_PYTHON /usr/bin/python3 CACHE FILEPATH "Debian's python3, which the ROS configs need")
set(DYNOBS_ROS_PACKAGES roscpp rosbag tf2 tf2_ros message_filters cv_bridge std_msgs
                        geometry_msgs sensor_msgs nav_msgs visualization_msgs tf2_msgs gencpp)
set(DYNOBS_HAVE_ROS OFF)
if(DYNOBS_BUILD_ROS)
  set(_dynobs_ros_missing)
  foreach(pkg IN LISTS DYNOBS_ROS_PACKAGES)
    # The package config files only: finding them runs nothing (ros/ loads them).
    find_file(_dynobs_ros_config NAMES ${pkg}Config.cmake
              PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/${pkg} /usr/share/${pkg}/cmake
              NO_DEFAULT_PATH NO_CACHE)
    if(NOT _dynobs_ros_config)
      list(APPEND _dynobs_ros_missing ${pkg})
    endif()
    unset(_dynobs_ros_config)
  endforeach()
  if(_dynobs_ros_missing OR NOT EXISTS ${DYNOBS_ROS_PYTHON})
    message(STATUS "ROS 1 packages not found (${_dynobs_ros_missing}): the node and bag "
                   "support are not built (scripts/install-deps.sh installs them)")
  else()
    set(DYNOBS_HAVE_ROS ON)
    add_subdirectory(ros)
    target_link_libraries(dynobs PRIVATE dynobs_ros)
    target_compile_definitions(dynobs PRIVATE DYNOBS_HAVE_ROS=1)
  endif()
endif()

# ROS 2 (issue 15, ros2/): rosbag2's MCAP container, read and written by dynobs_ros2 itself on
# liblz4 and libzstd for the compressed chunks, the CDR encoding and the ROS 2 messages; no ROS 2
# package needed. DYNOBS_HAVE_MCAP tells tests/ and fuzz/.
find_package(PkgConfig QUIET)
set(DYNOBS_HAVE_MCAP OFF)
if(PkgConfig_FOUND)
  pkg_check_modules(DYNOBS_LZ4 QUIET IMPORTED_TARGET liblz4)
  pkg_check_modules(DYNOBS_ZSTD QUIET IMPORTED_TARGET libzstd)
endif()
if(DYNOBS_LZ4_FOUND AND DYNOBS_ZSTD_FOUND)
  set(DYNOBS_HAVE_MCAP ON)
  add_subdirectory(ros2)
  # `dynobs run X.mcap` / a rosbag2 folder (apps/mcap_input.cpp, docs/ros2.md).
  target_sources(dynobs PRIVATE apps/mcap_input.cpp)
  target_link_libraries(dynobs PRIVATE dynobs_ros2)
  target_link_libraries(dynobs PRIVATE dynobs_ros2_output)  # sim --mcap, run --out-mcap
  target_compile_definitions(dynobs PRIVATE DYNOBS_HAVE_MCAP=1)
else()
  message(STATUS "liblz4 or libzstd not found (pkg-config liblz4, libzstd): MCAP support "
                 "(dynobs_ros2) is not built (scripts/install-deps.sh installs them)")
endif()

# Foxglove live view (issue 15, foxglove/): a WebSocket server speaking foxglove.websocket.v1,
# on Debian's header-only websocketpp, standalone asio and nlohmann-json. Built where the three
# are found; DYNOBS_HAVE_FOXGLOVE tells the CLI and tests/.
find_package(websocketpp QUIET)
find_package(nlohmann_json 3 QUIET)
find_path(DYNOBS_ASIO_INCLUDE_DIR asio.hpp)
if(websocketpp_FOUND AND nlohmann_json_FOUND AND DYNOBS_ASIO_INCLUDE_DIR)
  set(DYNOBS_HAVE_FOXGLOVE ON)
  add_subdirectory(foxglove)
  # `dynobs run --foxglove` (apps/foxglove_live.cpp): the results' ROS 2 messages, so MCAP too.
  if(DYNOBS_HAVE_MCAP)
    target_link_libraries(dynobs PRIVATE dynobs_foxglove)
    target_compile_definitions(dynobs PRIVATE DYNOBS_HAVE_FOXGLOVE=1)
  endif()
else()
  set(DYNOBS_HAVE_FOXGLOVE OFF)
  message(STATUS "websocketpp, standalone asio or nlohmann-json not found: the Foxglove server "
                 "(dynobs_foxglove, --foxglove) is not built (scripts/install-deps.sh installs "
                 "libwebsocketpp-dev libasio-dev nlohmann-json3-dev)")
endif()

if(DYNOBS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(DYNOBS_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(DYNOBS_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
