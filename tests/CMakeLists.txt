find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per module, test_<module>.cpp mirroring src/dynobs/.
set(DYNOBS_TESTS
  test_types test_point_grid test_stereo test_wls_filter test_point_cloud test_filters test_dbscan test_box_association
  test_tracker test_kalman test_motion test_motion_classifier test_cost_grid test_timing
  test_pipeline test_sim test_calibration test_poses test_dataset test_config_yaml test_writers test_visualization
  test_cli test_end_to_end test_clear_mot test_mot_csv test_pipelined_runner
  test_people_detector test_detections_csv test_cloud_metrics test_disparity_metrics test_eval_io
  test_run_metrics test_scenario_yaml test_sim_writer test_simulated_detector test_box_tracker
  test_people_fusion test_suite_report test_track_plot test_cli_bench
  test_real_pipeline)
foreach(name ${DYNOBS_TESTS})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE dynobs_io GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    DYNOBS_CLI="$<TARGET_FILE:dynobs>"
    DYNOBS_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  dynobs_target_options(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()
target_link_libraries(test_people_detector PRIVATE dynobs_detectors)
add_dependencies(test_cli dynobs)
add_dependencies(test_cli_bench dynobs)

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
gtest_discover_tests(test_pcl_baseline DISCOVERY_TIMEOUT 60)
