#!/usr/bin/env bash
# Issue 12's measured degradation: for each scenario, renders the clean dataset once, writes
# every fault of `dynobs fault` from it, runs and scores each (`dynobs run`, `dynobs eval`), and
# writes a Markdown table (fault, MOTA, MOTP, static precision, the input checks' counts):
#   scripts/fault-suite.sh OUT_DIR [DYNOBS_BINARY] [SCENARIO.yaml ...]
# Default scenarios: 01, 03 and 04. OUT_DIR/<scenario>/<fault>/ holds each dataset and its run/;
# OUT_DIR/faults.md the table. The runs use the default config (no people detector). A step
# whose eval.json exists is not run again (delete the folder to rerun it).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:?usage: fault-suite.sh OUT_DIR [DYNOBS] [SCENARIO.yaml ...]}"
dynobs="${2:-$root/build/dynobs}"
shift $(( $# >= 2 ? 2 : 1 ))
scenarios=("$@")
if [ ${#scenarios[@]} -eq 0 ]; then
  scenarios=("$root"/scenarios/01_*.yaml "$root"/scenarios/03_*.yaml "$root"/scenarios/04_*.yaml)
fi
faults=("clean" "drop" "drop-bursts" "duplicate" "jitter" "pose-jump" "desync" "baseline"
        "black-right" "exposure")
mkdir -p "$out"
table="$out/faults.md"
{
  echo "| scenario | fault | MOTA | MOTP [m] | static precision | skipped | frozen | desync | blank | time gaps | pose jumps |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|"
} > "$table.partial"
for scenario in "${scenarios[@]}"; do
  name="$(basename "$scenario" .yaml)"
  clean="$out/$name/clean"
  [ -f "$clean/eval.json" ] || "$dynobs" sim "$scenario" --out "$clean" --no-gt-images > /dev/null
  for fault in "${faults[@]}"; do
    data="$clean"
    [ "$fault" = clean ] || data="$out/$name/$fault"
    run="$data/run"
    if [ ! -f "$data/eval.json" ]; then
      [ "$fault" = clean ] || "$dynobs" fault "$clean" "$fault" --out "$data"
      "$dynobs" run "$data" --out "$run" --grid-every 0 --pictures-every 0 --ply-every 10 \
        > "$data/run.log"
      "$dynobs" eval "$data" "$run" --json > "$data/eval.json.partial"
      mv "$data/eval.json.partial" "$data/eval.json"
    fi
    jq -r --arg s "$name" --arg f "$fault" --slurpfile run "$run/summary.json" \
      '($run[0].input_faults) as $c |
       def f: if . == null then "-" else (. * 1000 | round / 1000 | tostring) end;
       "| \($s) | \($f) | \(.mot.mota | f) | \(.mot.motp | f) | \(.static_precision | f) | " +
       "\($c.skipped_frames) | \($c.frozen_images) | \($c.desyncs) | \($c.blank_images) | " +
       "\($c.time_gaps) | \($c.pose_jumps) |"' "$data/eval.json" >> "$table.partial"
    tail -n 1 "$table.partial"
  done
done
mv "$table.partial" "$table"
echo "wrote $table"
