#!/usr/bin/env bash
# Self-test of the ROS 2 reference tooling, without the C++ MCAP writer:
#   tools/ros2-reference/selftest.sh [PATH/TO/build/dynobs] [--keep DIR]
# With the dynobs binary, the dataset is rendered by `dynobs sim` from
# tests/data/ros_person_crossing.yaml (the first 40 frames are used); without it,
# make-test-dataset.mjs writes a small grey one, and a colour one for rgb8.
# Then, for each chunk compression (zstd, lz4, none): write-reference.mjs writes a recording,
# check-mcap.mjs checks it, selftest-verify.mjs compares it with the dataset (the first image's
# pixels with the PNG's, decoded without pngjs). Also: a rosbag2 folder (metadata.yaml), recordings
# that check-mcap must refuse (corrupt bytes, a truncated file, bytes after the closing magic,
# CDR with trailing bytes, ...), and foxglove-client.mjs against serve-mcap.mjs.
# Ends with "selftest: N passed, M failed"; exits 1 if any failed, 77 (skipped) without node
# or without node_modules (`npm ci` in tools/ros2-reference; scripts/install-deps.sh runs it).
set -uo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
dynobs=""
keep=""
while [ $# -gt 0 ]; do
  case "$1" in
    --keep) keep="$2"; shift 2 ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) dynobs="$1"; shift ;;
  esac
done

if ! command -v node >/dev/null; then
  echo "selftest: SKIP: no node (Debian: apt-get install nodejs npm; scripts/install-deps.sh)"; exit 77
fi
if [ ! -d "$here/node_modules/@mcap/core" ]; then
  echo "selftest: SKIP: no $here/node_modules (run: npm ci --prefix $here; scripts/install-deps.sh does)"; exit 77
fi

if [ -n "$keep" ]; then
  tmp="$keep"; rm -rf "$tmp"; mkdir -p "$tmp"
else
  tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
fi
server_pid=""
cleanup_server() { if [ -n "$server_pid" ]; then kill "$server_pid" 2>/dev/null; wait "$server_pid" 2>/dev/null; server_pid=""; fi; }
trap 'cleanup_server; [ -z "$keep" ] && rm -rf "$tmp"' EXIT

passed=0
failed=0
ok() { echo "PASS $1"; passed=$((passed + 1)); }
bad() { echo "FAIL $1"; [ -n "${2:-}" ] && sed 's/^/     /' "$2" | tail -20; failed=$((failed + 1)); }
# expect_ok NAME CMD...: CMD must exit 0
expect_ok() { local name="$1"; shift; if "$@" >"$tmp/log" 2>&1; then ok "$name"; else bad "$name" "$tmp/log"; fi; }
# expect_refused NAME FILE: check-mcap must exit 1 with a message on stderr
expect_refused() {
  node "$here/check-mcap.mjs" "$2" --quiet >"$tmp/log" 2>&1
  local rc=$?
  if [ $rc -eq 1 ] && grep -q "^check-mcap: " "$tmp/log"; then ok "$1 refused: $(head -1 "$tmp/log" | cut -c1-150)"; else bad "$1 refused (exit $rc)" "$tmp/log"; fi
}

# --- the dataset ---
frames=""
if [ -n "$dynobs" ]; then
  expect_ok "dynobs sim ros_person_crossing" "$dynobs" sim "$repo/tests/data/ros_person_crossing.yaml" --out "$tmp/dataset"
  frames=40
  datasets=("$tmp/dataset")
else
  expect_ok "make-test-dataset (grey)" node "$here/make-test-dataset.mjs" "$tmp/dataset" --frames 8
  expect_ok "make-test-dataset (colour)" node "$here/make-test-dataset.mjs" "$tmp/dataset-color" --frames 4 --color
  datasets=("$tmp/dataset" "$tmp/dataset-color")
fi
max=()
verify_frames=()
if [ -n "$frames" ]; then max=(--max-frames "$frames"); verify_frames=(--frames "$frames"); fi

# --- reference recordings in each compression, checked ---
for c in zstd lz4 none; do
  expect_ok "write-reference --compression $c" node "$here/write-reference.mjs" "$tmp/dataset" "$tmp/ref-$c.mcap" --compression "$c" --compressed-images "${max[@]}"
  expect_ok "check-mcap ref-$c.mcap" node "$here/check-mcap.mjs" "$tmp/ref-$c.mcap" --json "$tmp/ref-$c.json" --quiet --strict
  expect_ok "ref-$c.mcap matches the dataset" node "$here/selftest-verify.mjs" "$tmp/ref-$c.json" "$tmp/dataset" --compressed-images --compression "$c" "${verify_frames[@]}"
done
if [ ${#datasets[@]} -gt 1 ]; then
  expect_ok "write-reference (colour, rgb8)" node "$here/write-reference.mjs" "$tmp/dataset-color" "$tmp/ref-color.mcap" --compression lz4
  expect_ok "check-mcap ref-color.mcap" node "$here/check-mcap.mjs" "$tmp/ref-color.mcap" --json "$tmp/ref-color.json" --quiet --strict
  expect_ok "ref-color.mcap matches the dataset" node "$here/selftest-verify.mjs" "$tmp/ref-color.json" "$tmp/dataset-color" --compression lz4
fi

# --- rosbag2 folder ---
bag="$tmp/bag"
expect_ok "write-reference --rosbag2-folder" node "$here/write-reference.mjs" "$tmp/dataset" "$bag" --rosbag2-folder "${max[@]}"
expect_ok "check-mcap bag/bag_0.mcap" node "$here/check-mcap.mjs" "$bag/bag_0.mcap" --json "$tmp/bag.json" --quiet --strict
if [ -f "$bag/metadata.yaml" ] \
   && grep -q '^rosbag2_bagfile_information:$' "$bag/metadata.yaml" \
   && grep -q '^  version: 8$' "$bag/metadata.yaml" \
   && grep -q '^  storage_identifier: mcap$' "$bag/metadata.yaml" \
   && grep -A1 '^  relative_file_paths:$' "$bag/metadata.yaml" | grep -q '^    - bag_0.mcap$' \
   && [ "$(grep -c '^    - topic_metadata:$' "$bag/metadata.yaml")" = 5 ]; then
  ok "bag/metadata.yaml: version 8, mcap, bag_0.mcap, 5 topics"
else
  bad "bag/metadata.yaml" "$bag/metadata.yaml"
fi
count_yaml="$(sed -n 's/^  message_count: //p' "$bag/metadata.yaml")"
count_mcap="$(node -e 'console.log(JSON.parse(require("fs").readFileSync(process.argv[1])).message_count)' "$tmp/bag.json")"
if [ -n "$count_yaml" ] && [ "$count_yaml" = "$count_mcap" ]; then ok "metadata.yaml message_count $count_yaml = the file's"; else bad "metadata.yaml message_count '$count_yaml', the file has '$count_mcap'"; fi

# --- what check-mcap must refuse ---
expect_ok "selftest-bad-mcap good: accepted" bash -c "node '$here/selftest-bad-mcap.mjs' '$tmp/good.mcap' good && node '$here/check-mcap.mjs' '$tmp/good.mcap' --quiet"
node "$here/selftest-bad-mcap.mjs" "$tmp/unindexed.mcap" unindexed
expect_ok "an unindexed file with --stream-only: accepted" node "$here/check-mcap.mjs" "$tmp/unindexed.mcap" --stream-only --quiet
expect_refused "an unindexed file without --stream-only" "$tmp/unindexed.mcap"
for k in trailing-bytes truncated bad-encapsulation nonzero-padding no-schema image-size; do
  node "$here/selftest-bad-mcap.mjs" "$tmp/bad-$k.mcap" "$k"
  expect_refused "CDR $k" "$tmp/bad-$k.mcap"
done
src="$tmp/ref-none.mcap"
size=$(stat -c %s "$src")
head -c $((size - 100)) "$src" >"$tmp/cut.mcap"; expect_refused "truncated file" "$tmp/cut.mcap"
{ cat "$src"; printf 'trailing'; } >"$tmp/trailing.mcap"; expect_refused "bytes after the closing magic" "$tmp/trailing.mcap"
flip() { cp "$1" "$2"; node -e 'const fs=require("fs");const f=process.argv[1],o=Number(process.argv[2]);const fd=fs.openSync(f,"r+");const b=Buffer.alloc(1);fs.readSync(fd,b,0,1,o);b[0]^=0x5a;fs.writeSync(fd,b,0,1,o);fs.closeSync(fd)' "$2" "$3"; }
flip "$src" "$tmp/flip-data.mcap" $((size / 2)); expect_refused "a flipped byte in a chunk (none)" "$tmp/flip-data.mcap"
zsize=$(stat -c %s "$tmp/ref-zstd.mcap")
flip "$tmp/ref-zstd.mcap" "$tmp/flip-zstd.mcap" $((zsize / 3)); expect_refused "a flipped byte in a chunk (zstd)" "$tmp/flip-zstd.mcap"
lsize=$(stat -c %s "$tmp/ref-lz4.mcap")
flip "$tmp/ref-lz4.mcap" "$tmp/flip-lz4.mcap" $((lsize / 3)); expect_refused "a flipped byte in a chunk (lz4)" "$tmp/flip-lz4.mcap"
flip "$src" "$tmp/flip-summary.mcap" $((size - 60)); expect_refused "a flipped byte in the summary" "$tmp/flip-summary.mcap"

# --- foxglove-client against serve-mcap ---
node "$here/serve-mcap.mjs" "$tmp/ref-none.mcap" --port 0 >"$tmp/serve.log" 2>&1 &
server_pid=$!
url=""
for _ in $(seq 1 120); do
  url="$(sed -n 's/^serve-mcap: listening on //p' "$tmp/serve.log")"
  [ -n "$url" ] && break
  sleep 0.25
done
if [ -z "$url" ]; then
  bad "serve-mcap did not start" "$tmp/serve.log"
else
  ok "serve-mcap listening on $url"
  if node "$here/foxglove-client.mjs" "$url" --topic /stereo/left/image_rect --count 3 --timeout 20 >"$tmp/client.out" 2>"$tmp/client.err"; then
    ok "foxglove-client: 3 messages on /stereo/left/image_rect"
  else
    bad "foxglove-client /stereo/left/image_rect" "$tmp/client.err"
  fi
  if node -e '
      const fs = require("fs");
      const lines = fs.readFileSync(process.argv[1], "utf8").trim().split("\n").map(JSON.parse);
      const ref = JSON.parse(fs.readFileSync(process.argv[2])).topics["/stereo/left/image_rect"].first_message;
      const info = lines.find((l) => l.type === "serverInfo");
      const chans = lines.find((l) => l.type === "channels");
      const msgs = lines.filter((l) => l.type === "message");
      const ok = info && chans && chans.channels.some((c) => c.topic === "/stereo/left/image_rect" && c.encoding === "cdr" && c.schemaEncoding === "ros2msg")
        && msgs.length === 3 && JSON.stringify(msgs[0].message) === JSON.stringify(ref);
      process.exit(ok ? 0 : 1);' "$tmp/client.out" "$tmp/ref-none.json"; then
    ok "foxglove-client: serverInfo, channels, the first message as check-mcap decodes it"
  else
    bad "foxglove-client output" "$tmp/client.out"
  fi
  node "$here/foxglove-client.mjs" "$url" --topic /not/advertised --timeout 2 >/dev/null 2>"$tmp/client.err"
  rc=$?
  if [ $rc -eq 1 ] && grep -q "not advertised" "$tmp/client.err"; then ok "foxglove-client: a topic not advertised -> exit 1"; else bad "foxglove-client /not/advertised (exit $rc)" "$tmp/client.err"; fi
  cleanup_server
fi
node "$here/foxglove-client.mjs" ws://127.0.0.1:9 --topic /x --timeout 5 >/dev/null 2>"$tmp/client.err"
rc=$?
if [ $rc -eq 1 ]; then ok "foxglove-client: no server -> exit 1"; else bad "foxglove-client no server (exit $rc)" "$tmp/client.err"; fi

echo "selftest: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
