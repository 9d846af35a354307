#!/usr/bin/env bash
# Renders every scenario of scenarios/ with `dynobs sim` and runs `dynobs run` on each:
#   scripts/render-suite.sh [OUT_DIR] [DYNOBS_BINARY]
# OUT_DIR/<scenario>/ holds the dataset (with gt/), OUT_DIR/<scenario>/run/ the pipeline's output.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-$root/out/suite}"
dynobs="${2:-$root/build/dynobs}"
mkdir -p "$out"
for scenario in "$root"/scenarios/*.yaml; do
  name="$(basename "$scenario" .yaml)"
  rm -rf "${out:?}/$name"
  "$dynobs" sim "$scenario" --out "$out/$name"
  "$dynobs" run "$out/$name" --out "$out/$name/run" --pictures-every 40 --grid-every 40 \
    --ply-every 10 > "$out/$name/run.log"
  tail -n 1 "$out/$name/run.log" >/dev/null
  grep -m1 "frames:" "$out/$name/run.log" | sed "s/^/$name: /"
done
