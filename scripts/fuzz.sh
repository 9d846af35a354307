#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ (clang, ASan + UBSan) and runs each for SECONDS on a
# copy of its seed corpus (fuzz/corpus/NAME/ is never written to), as many at a time as there
# are cores. Prints, per harness, the runs, execs/s, coverage (cov = edges, ft = features) and
# the grown corpus; exits 1 on any finding
# (crash, sanitizer report, escaped exception, timeout, memory limit), naming the saved input.
# Usage: scripts/fuzz.sh [SECONDS=60] [BUILD_DIR=build-fuzz]        (CI: scripts/fuzz.sh 20)
set -euo pipefail
seconds="${1:-60}"
build="${2:-build-fuzz}"
cd "$(dirname "$0")/.."

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# A new build folder gets no tests; one that scripts/sanitize.sh address configured keeps them
# (the same instrumented libraries serve both).
tests=()
[ -f "$build/CMakeCache.txt" ] || tests=(-DDYNOBS_BUILD_TESTS=OFF)
# Line tables only (as scripts/sanitize.sh address, which shares the folder): stack traces keep
# file and line.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
      "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG" \
      -DDYNOBS_BUILD_FUZZERS=ON "${tests[@]}" "${launcher[@]}" >/dev/null
cmake --build "$build" --target dynobs_fuzzers -j "$(nproc)"

# The value after "KEY: " in a libFuzzer log ("-" when absent).
stat() { grep -o "$1 *[0-9]*" "$2" | tail -1 | grep -o '[0-9]*$' || echo -; }

export UBSAN_OPTIONS="print_stacktrace=1:${UBSAN_OPTIONS:-}"
# One harness on a copy of its seeds; its exit status into WORK/status.
fuzz_one() {
    local name="$1" seeds="fuzz/corpus/$1/" work="$build/fuzz-runs/$1" status=0
    rm -rf "$work"
    mkdir -p "$work/corpus" "$work/findings"
    cp "$seeds"* "$work/corpus/"
    local options=(-max_total_time="$seconds" -timeout=1 -rss_limit_mb=2048 -malloc_limit_mb=1024
                   -print_final_stats=1 -artifact_prefix="$work/findings/")
    [ -f "fuzz/dict/$name.dict" ] && options+=(-dict="fuzz/dict/$name.dict")
    "$build/fuzz/fuzz_$name" "${options[@]}" "$work/corpus" >"$work/log" 2>&1 || status=$?
    echo "$status" >"$work/status"
}

# The harnesses run one per core at a time (each is one process on one core).
names=()
for seeds in fuzz/corpus/*/; do names+=("$(basename "$seeds")"); done
running=0
for name in "${names[@]}"; do
    if [ "$running" -ge "$(nproc)" ]; then wait -n; running=$((running - 1)); fi
    fuzz_one "$name" &
    running=$((running + 1))
done
wait

findings=()
printf '%-18s %10s %8s %7s %7s %7s\n' harness runs exec/s cov ft corpus
for name in "${names[@]}"; do
    work="$build/fuzz-runs/$name"
    status="$(cat "$work/status" 2>/dev/null || echo missing)"
    printf '%-18s %10s %8s %7s %7s %7s\n' "$name" \
        "$(stat 'stat::number_of_executed_units:' "$work/log")" \
        "$(stat 'stat::average_exec_per_sec:' "$work/log")" \
        "$(stat ' cov:' "$work/log")" "$(stat ' ft:' "$work/log")" \
        "$(find "$work/corpus" -type f | wc -l)"
    if [ "$status" != 0 ] || [ -n "$(ls -A "$work/findings")" ]; then
        findings+=("$name (exit $status, log $work/log): $(ls -d "$work"/findings/* 2>/dev/null |
                                                          tr '\n' ' ')")
    fi
done

if [ ${#findings[@]} -gt 0 ]; then
    echo "fuzz: findings (rerun one with: $build/fuzz/fuzz_NAME FILE):" >&2
    printf '  %s\n' "${findings[@]}" >&2
    exit 1
fi
echo "fuzz: no findings in ${seconds} s per harness"
