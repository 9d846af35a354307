#!/usr/bin/env bash
# Writes tests/golden/results.json: the scenario suite rendered, run with the simulated detector
# on and off and scored by `dynobs bench`. tests/test_suite_golden.cpp compares a fresh run with
# it (timings aside). Run it only for a change that means to change the results, commit the new
# file on its own and say in the commit what moved and why.
#   scripts/update-golden.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
dynobs="${1:-build}/dynobs"
[ -x "$dynobs" ] || { echo "update-golden: no $dynobs (build first)" >&2; exit 1; }
work="$(mktemp -d "${TMPDIR:-/tmp}/dynobs-golden.XXXXXX")"
trap 'rm -rf "$work"' EXIT
"$dynobs" bench scenarios --out "$work/report" --data "$work/data" --detector both
cp "$work/report/results.json" tests/golden/results.json
echo "update-golden: wrote tests/golden/results.json"
