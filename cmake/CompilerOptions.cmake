# Warnings, standard and include path for every dynobs target.
if(DYNOBS_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DYNOBS_BUILD_FUZZERS needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                      "configure with -DCMAKE_CXX_COMPILER=clang++ (or run scripts/fuzz.sh)")
endif()

# LLVM's lld links where the compiler can use it (Debian's lld, scripts/install-deps.sh): the
# test executables link each core library and OpenCV, three to four times faster than with
# GNU ld (1.8 s against 0.5 s for test_pipeline under ASan), which CI pays in each of its builds.
# DYNOBS_LINKER=default keeps the compiler's own linker.
set(DYNOBS_LINKER "lld" CACHE STRING "the linker: lld (where available) or default")
if(DYNOBS_LINKER STREQUAL "lld")
  include(CheckLinkerFlag)
  check_linker_flag(CXX "-fuse-ld=lld" DYNOBS_HAVE_LLD)
  if(DYNOBS_HAVE_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
elseif(NOT DYNOBS_LINKER STREQUAL "default")
  message(FATAL_ERROR "DYNOBS_LINKER is '${DYNOBS_LINKER}': lld or default")
endif()

# The libraries that fuzz/'s harnesses fuzz (the parsers of every input file).
set(DYNOBS_FUZZED_LIBRARIES dynobs_io dynobs_config dynobs_sim_io dynobs_report dynobs_ros
                            dynobs_ros2 dynobs_foxglove)

function(dynobs_target_options target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(${target} PRIVATE -Wall -Wextra -pedantic)
  # UBSan's object-size check is left out beside ASan, which checks every access against the
  # object's real bounds at run time: its compile-time bounds kept Eigen's small functions from
  # inlining (346 of them out of line in renderer.cpp against 86 without it) and made each file
  # slower to compile (renderer.cpp 11.3 s against 9.3 s).
  if(DYNOBS_BUILD_FUZZERS)
    # UBSan aborts on its first report, so that libFuzzer saves the input.
    target_compile_options(${target} PUBLIC -fsanitize=address,undefined -fno-sanitize=object-size
                                            -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
    # libFuzzer's coverage hooks only in the libraries whose parsers the harnesses fuzz (and
    # the harnesses, fuzz/); only the fuzz/ executables link its main(). The algorithms (core,
    # pipeline, renderer) run in this build for the ASan tests alone, where the hooks only
    # slowed them down (the renderer 30 %: a 30-frame render 10 s with them, 7 s without).
    if(target IN_LIST DYNOBS_FUZZED_LIBRARIES OR target MATCHES "^fuzz_")
      target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
    endif()
  elseif(DYNOBS_USE_ASAN)
    # UBSan does not recover: a report fails the test that caused it.
    target_compile_options(${target} PUBLIC -fsanitize=address,undefined
                                            -fno-sanitize=object-size
                                            -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  endif()
  if(DYNOBS_USE_TSAN)
    target_compile_options(${target} PUBLIC -fsanitize=thread -fno-omit-frame-pointer)
    target_link_options(${target} PUBLIC -fsanitize=thread)
  endif()
endfunction()
