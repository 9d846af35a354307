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
