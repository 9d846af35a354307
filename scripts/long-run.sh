#!/usr/bin/env bash
# The long-run check of issue 12 (docs/RELIABILITY.md): renders the long scenario
# (scenarios/long/hall_loop_2000_frames.yaml, 2,000 frames) once, runs it looped LOOPS times
# (20,000 frames by default) and prints the process's resident and peak memory every 2,000 frames
# from the run's memory.csv, as a Markdown table. Exits 1 when the peak grew by 5 % or more from
# frame 2,000 to the end.
#   scripts/long-run.sh [WORK_DIR] [LOOPS] [DYNOBS] [-- more `dynobs run` options]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-out/long-run}
loops=${2:-10}
dynobs=${3:-$root/build/dynobs}
shift $(( $# < 3 ? $# : 3 ))
[ "${1:-}" = "--" ] && shift
[ -f "$work/data/times.txt" ] ||
  "$dynobs" sim "$root/scenarios/long/hall_loop_2000_frames.yaml" --out "$work/data"
start=$(date +%s)
"$dynobs" run "$work/data" --out "$work/run" --loop "$loops" --grid-every 0 --pictures-every 0 "$@" \
  > "$work/run.log"
echo "dynobs run --loop $loops: $(( $(date +%s) - start )) s wall; $(tail -n +2 "$work/run.log" | head -1)"
awk -F, 'NR > 1 && $1 % 2000 == 0 {
           printf "| %6d | %8.1f | %8.1f |\n", $1, $3 / 1024, $4 / 1024
           if ($1 == 2000) base = $4
           last = $4; frame = $1
         }
         BEGIN { print "| frame | resident [MiB] | peak [MiB] |"; print "|---:|---:|---:|" }
         END {
           if (!base) { print "no row for frame 2000 in memory.csv" > "/dev/stderr"; exit 1 }
           growth = 100 * (last - base) / base
           printf "\npeak memory growth from frame 2000 to frame %d: %+.2f %%\n", frame, growth
           exit growth >= 5
         }' "$work/run/memory.csv"
