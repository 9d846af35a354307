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

function(dynobs_target_options target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(${target} PRIVATE -Wall -Wextra -pedantic)
  # UBSan's object-size check is left out beside ASan, which checks every access against the
  # object's real bounds at run time: its compile-time bounds kept Eigen's small functions from
  # inlining (346 of them left out of line in renderer.cpp against 86 without it), which made the
  # renderer 20-30 times slower than in Release and each file about 20 % slower to compile.
  if(DYNOBS_BUILD_FUZZERS)
    # libFuzzer's coverage hooks in every library; only the fuzz/ executables link its main().
    # UBSan aborts on its first report, so that libFuzzer saves the input.
    target_compile_options(${target} PUBLIC -fsanitize=fuzzer-no-link,address,undefined
                                            -fno-sanitize=object-size
                                            -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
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
