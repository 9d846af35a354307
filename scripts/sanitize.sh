#!/usr/bin/env bash
# The tests under the sanitizers (issue 12, docs/RELIABILITY.md), in a build folder of their own:
#   scripts/sanitize.sh address [BUILD_DIR]  AddressSanitizer + UndefinedBehaviorSanitizer: every
#                                            test but the golden suite. Built with clang in the
#                                            fuzzers' build folder (build-fuzz; libFuzzer's
#                                            coverage hooks do not change what a test does), so
#                                            that CI builds the instrumented libraries once for
#                                            both: scripts/fuzz.sh then only links its harnesses.
#   scripts/sanitize.sh thread [BUILD_DIR]   ThreadSanitizer: the tests of the threaded parts, the
#                                            pipelined runner with its stereo worker and detector
#                                            thread (what `dynobs run` runs) and the renderer's
#                                            threads, and the Foxglove server's thread beside the
#                                            publishing one (build-tsan; only their libraries are
#                                            built)
# A sanitizer report fails the test that caused it (UBSan does not recover; ASan, LeakSanitizer
# and TSan end the process with an error).
set -euo pipefail
cd "$(dirname "$0")/.."
kind=${1:-}
# Line tables only, no variable info: the reports' stack traces keep file and line, and the
# instrumented build compiles and links in less time (the same value as scripts/fuzz.sh).
clang_debug="-O2 -gline-tables-only -DNDEBUG"
jobs=$(nproc)
case "$kind" in
  address)
    build=${2:-build-fuzz}
    flags=(-DCMAKE_CXX_COMPILER=clang++ -DDYNOBS_BUILD_FUZZERS=ON -DDYNOBS_BUILD_TESTS=ON
           "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=$clang_debug")
    targets=(all)
    # Left out: the golden suite (minutes of Release time), and five long scenario runs whose
    # code the shorter tests run under ASan too (CI's time budget, docs/RELIABILITY.md): the
    # 110 m rolling drive (CostGrid.* and CliOutput.ARollingGrid... roll the grid), two stereo
    # odometry drives (CliOdometry, PipelineOdometry's other tests, StereoOdometry.*), the
    # end-to-end scene (Pipeline.MovingObject... and PipelinedRunner.* on end_to_end_3) and the
    # corrupt-byte sweep of a bag (fuzz_bag, in this build, fuzzes the same reader). And the
    # checks against the ROS 2 reference implementations, whose time goes to Node (not
    # instrumented) and whose verdicts (format conformance, the folder run's tracks) are the
    # Release run's: the MCAP reader and writers run under ASan in McapStream.* (with its
    # corrupt-byte sweep), Ros2Output.*, the other CliMcapOut tests and fuzz_mcap.
    # One ctest test per binary (tests/CMakeLists.txt, DYNOBS_TESTS_PER_BINARY), gtest's filter
    # leaving these tests out.
    left_out=('RollingGrid.OnA110m*' 'PipelineOdometry.EstimatesItsOwnPoses*'
              'PipelineOdometry.ATexturelessStretch*' 'EndToEnd.MovingObject*'
              'BagStream.CorruptBytes*' 'CliMcap.*' 'CliMcapOut.TheReferenceImplementation*'
              'CliMcapOut.SimMcapAgreesWithTheReferenceWriter*' 'CliMcapOut.OutFoxgloveHolds*')
    select=(-E '^test_suite_golden$')
    export GTEST_FILTER=${GTEST_FILTER:--$(IFS=:; echo "${left_out[*]}")}
    export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1}
    export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
    # The ROS node's test plays its bag at a quarter of the real rate: the instrumented node is
    # several times slower, and the test counts dropped frames.
    export DYNOBS_ROS_TEST_RATE=${DYNOBS_ROS_TEST_RATE:-0.25}
    ;;
  thread)
    build=${2:-build-tsan}
    # GCC's -g1: line tables and functions, no local variables (TSan's reports name the lines)
    flags=(-DDYNOBS_USE_TSAN=ON "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG")
    targets=(test_worker_thread test_pipelined_runner test_sim test_frame_mailbox)
    filter='WorkerThread.*:PipelinedRunner.*:Sim.RenderIsDeterministic*:FrameMailbox.*'
    # The Foxglove server, where it is built (tests/CMakeLists.txt: DYNOBS_HAVE_FOXGLOVE).
    cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo "${flags[@]}" >/dev/null
    buildable=$(cmake --build "$build" --target help)  # (grep -q in a pipe: SIGPIPE, pipefail)
    if grep -q ' test_foxglove_server$' <<<"$buildable"; then
      targets+=(test_foxglove_server)
      filter+=':FoxgloveServer.*'
    fi
    # One ctest test per binary (DYNOBS_TESTS_PER_BINARY), gtest's filter picking the tests;
    # ctest adds the renderings they read (TestData.*).
    select=(-R "^($(IFS='|'; echo "${targets[*]}"))\$")
    export GTEST_FILTER=${GTEST_FILTER:-$filter}
    export TSAN_OPTIONS=${TSAN_OPTIONS:-second_deadlock_stack=1}
    ;;
  *)
    echo "usage: scripts/sanitize.sh address|thread [BUILD_DIR]" >&2
    exit 2
    ;;
esac
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDYNOBS_TESTS_PER_BINARY=ON "${flags[@]}" \
      "${launcher[@]}" >/dev/null
cmake --build "$build" -j "$jobs" --target "${targets[@]}"
cd "$build"
ctest --output-on-failure -j "$jobs" "${select[@]}"
