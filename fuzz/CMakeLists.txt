# libFuzzer harnesses, one per parser (fuzz/README.md): DYNOBS_BUILD_FUZZERS=ON, clang only.
# Each executable is build/fuzz/fuzz_NAME; its seeds are fuzz/corpus/NAME/, its dictionary (if
# any) fuzz/dict/NAME.dict. `dynobs_fuzzers` builds them all.
add_custom_target(dynobs_fuzzers)

function(dynobs_fuzzer name)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  dynobs_target_options(fuzz_${name})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(dynobs_fuzzers fuzz_${name})
endfunction()

dynobs_fuzzer(calibration dynobs_io)
dynobs_fuzzer(poses dynobs_io)
dynobs_fuzzer(times dynobs_io)
dynobs_fuzzer(config_yaml dynobs_config)
dynobs_fuzzer(scenario_yaml dynobs_sim_io)
dynobs_fuzzer(ply dynobs_io)
dynobs_fuzzer(mot_csv dynobs_io)
dynobs_fuzzer(detections_csv dynobs_io)
dynobs_fuzzer(tracks_csv dynobs_report)
dynobs_fuzzer(gt_objects_csv dynobs_report)
dynobs_fuzzer(middlebury_calib dynobs_report)
dynobs_fuzzer(pfm dynobs_report)
# The bag reader (ros/, BagStream), where the ROS 1 packages are: clang links Debian's gcc-built
# librosbag and tf2 (one libstdc++); they are not instrumented, as OpenCV is not.
if(DYNOBS_HAVE_ROS)
  dynobs_fuzzer(bag dynobs_ros)
endif()
# The MCAP reader (ros2/, McapReader), where liblz4 and libzstd are: from memory, no file.
if(DYNOBS_HAVE_MCAP)
  dynobs_fuzzer(mcap dynobs_ros2)
endif()
# The Foxglove live view's client messages (foxglove/, DecodeClientRequest): from the network.
if(DYNOBS_HAVE_FOXGLOVE)
  dynobs_fuzzer(foxglove_request dynobs_foxglove)
endif()
