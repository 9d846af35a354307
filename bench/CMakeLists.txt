# Google Benchmark micro-benchmarks per module and of the whole pipeline (off by default:
# option DYNOBS_BUILD_BENCH in the top-level CMakeLists). System package: libbenchmark-dev.
find_package(benchmark REQUIRED)

add_executable(dynobs_bench
  bench_fixture.cpp
  bench_modules.cpp
  bench_stereo.cpp
  bench_pipeline.cpp)
target_link_libraries(dynobs_bench PRIVATE dynobs_pipeline dynobs_sim benchmark::benchmark)
dynobs_target_options(dynobs_bench)
set_target_properties(dynobs_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# PCL baseline (issue 6): PCL vs dynobs core, per step and whole, side by side.
if(DYNOBS_HAVE_PCL)
  target_sources(dynobs_bench PRIVATE bench_pcl.cpp)
  target_link_libraries(dynobs_bench PRIVATE dynobs_pcl_baseline)
endif()

# Issue 14: the ROS node's own cost per frame (conversions and messages).
if(DYNOBS_HAVE_ROS)
  target_sources(dynobs_bench PRIVATE bench_ros.cpp)
  target_link_libraries(dynobs_bench PRIVATE dynobs_ros)
endif()

# Issue 13: the stereo odometry side by side with OpenCV contrib's RGB-D odometries (cv::rgbd)
# on rendered datasets with ground truth: dynobs_odometry_comparison DATASET... [--max-frames N].
add_executable(dynobs_odometry_comparison odometry_comparison.cpp odometry_methods.cpp)
target_link_libraries(dynobs_odometry_comparison PRIVATE dynobs_io dynobs_eval opencv_rgbd)
dynobs_target_options(dynobs_odometry_comparison)
set_target_properties(dynobs_odometry_comparison PROPERTIES
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
