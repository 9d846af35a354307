#!/usr/bin/env bash
# Turns the ETH BAHNHOF stereo frames (../shared/data/eth-bahnhof-stereo/) into a dynobs dataset
# folder (docs/dataset-format.md) without copying any image:
#   scripts/eth-dataset.sh SRC_DIR OUT_DIR [--height M] [--pitch DEG] [--roll DEG] [--speed MPS]
#                          [--no-poses]
# OUT_DIR/left and OUT_DIR/right are symlinks to SRC_DIR/left and SRC_DIR/right; calib.yaml is the
# unrectified-rig form, parsed from SRC_DIR/calibration/stereo_calibration_bahnhof.proto.txt;
# times.txt holds one time per frame at the sequence's frame rate; poses.txt one pose per frame.
#
# The sequence has no poses. The pose written is that of a forward-looking left camera at
# --height metres above the ground (world z up, ground z = 0), pitched down by --pitch degrees
# and rolled by --roll degrees about the viewing direction (positive lowers its right side), with
# world x forward and y to the left. With --speed 0 (the default) it is the same pose for
# every frame: the camera is taken to stand still although the platform was pushed forward, so the
# static street moves towards the camera in the world frame and the motion voting (paper III-D)
# sees it move at the pushing speed; only the people detector fusion (III-F) separates the people
# from it. --speed V > 0 moves the camera along world x at V m/s instead (a constant-velocity
# guess, not odometry). Defaults: see docs/people-detector.md, "The whole pipeline on real frames".
# --no-poses writes no poses.txt: `dynobs run` then estimates the poses with its own stereo
# odometry (docs/odometry.md), and the pose options are not used.
set -euo pipefail

usage() {
  echo "usage: $0 SRC_DIR OUT_DIR [--height M] [--pitch DEG] [--roll DEG] [--speed MPS]" \
    "[--no-poses]" >&2
  exit 2
}
[ $# -ge 2 ] || usage
src="$1"
out="$2"
shift 2
# Defaults: the mean over the 11 frames of a RANSAC plane fit to the ground of each frame's
# stereo cloud (SGBM without the WLS filter, which bends slanted surfaces; docs/people-detector.md).
height=0.97   # [m] camera height above the ground (0.966..0.977 over the frames)
pitch=0.95    # [deg] downward pitch of the raw left camera (1.43 at frame 1 .. 0.50 at frame 10)
roll=-1.7     # [deg] roll about the viewing direction (-1.54 .. -1.83)
speed=0.0     # [m/s] forward speed of the constant-velocity guess (0: a fixed pose)
poses=1
while [ $# -gt 0 ]; do
  if [ "$1" = "--no-poses" ]; then
    poses=0
    shift
    continue
  fi
  [ $# -ge 2 ] || usage
  case "$1" in
    --height) height="$2" ;;
    --pitch) pitch="$2" ;;
    --roll) roll="$2" ;;
    --speed) speed="$2" ;;
    *) usage ;;
  esac
  shift 2
done
# Frame rate: "~14 fps in the original sequence" (SOURCE.txt of the data).
fps=14

proto="$src/calibration/stereo_calibration_bahnhof.proto.txt"
for need in "$src/left" "$src/right"; do
  [ -d "$need" ] || { echo "$0: $need: not a folder" >&2; exit 1; }
done
[ -f "$proto" ] || { echo "$0: $proto: no such file" >&2; exit 1; }
for value in "$height" "$pitch" "$roll" "$speed"; do
  awk -v v="$value" 'BEGIN { exit !(v ~ /^-?[0-9]+(\.[0-9]+)?$/) }' ||
    { echo "$0: '$value' is not a number" >&2; exit 2; }
done

mkdir -p "$out"
trap 'rm -f "$out/calib.yaml.tmp"' EXIT
src_abs="$(cd "$src" && pwd)"
for side in left right; do
  if [ -e "$out/$side" ] && [ ! -L "$out/$side" ]; then
    echo "$0: $out/$side exists and is not a symlink; refusing to replace it" >&2
    exit 1
  fi
  ln -sfn "$src_abs/$side" "$out/$side"
done

# calib.yaml from the text proto: blocks "name {", fields "key: value", "#" comments. The left
# camera's pose must be the identity (the proto gives the right camera's pose relative to it).
awk -v file="$proto" '
  function fail(msg) { printf "%s: %s\n", file, msg > "/dev/stderr"; failed = 1; exit 1 }
  { sub(/#.*/, "") }
  /\{/ { split($0, a, "{"); name = a[1]; gsub(/[ \t]/, "", name); path = path "/" name; next }
  /\}/ { sub(/\/[^\/]*$/, "", path); next }
  /:/ {
    key = $0; sub(/:.*/, "", key); gsub(/[ \t]/, "", key)
    value = $0; sub(/^[^:]*:/, "", value); gsub(/[ \t]/, "", value)
    if (key == "name") next
    if (value !~ /^[-+]?[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?$/)
      fail("field " path "/" key ": not a number: " value)
    v[path "/" key] = value
  }
  function get(k) { if (!(k in v)) fail("missing field " k); return v[k] }
  function matrix(cam, block, prefix, n,    i, j, s) {
    s = ""
    for (i = 1; i <= n; ++i) for (j = 1; j <= 3; ++j)
      s = s (s == "" ? "" : ", ") get("/" cam "/" block "/" prefix i j)
    return "[" s "]"
  }
  function distortion(cam) {
    return "[" get("/" cam "/radial_distortion/k1") ", " get("/" cam "/radial_distortion/k2") \
           ", 0, 0]"
  }
  END {
    if (failed) exit 1
    if (path != "") fail("unbalanced braces")
    for (i = 1; i <= 3; ++i) {
      if (get("/left_camera/pose/translation/t" i) + 0 != 0) fail("left camera pose not identity")
      for (j = 1; j <= 3; ++j)
        if (get("/left_camera/pose/rotation/r" i j) + 0 != (i == j))
          fail("left camera pose not identity")
    }
    print "# ETH BAHNHOF (Ess et al. 2008), made by scripts/eth-dataset.sh from"
    print "# " file
    print "K1: " matrix("left_camera", "internal_parameters", "k", 3)
    print "D1: " distortion("left_camera")
    print "K2: " matrix("right_camera", "internal_parameters", "k", 3)
    print "D2: " distortion("right_camera")
    print "R: " matrix("right_camera", "pose/rotation", "r", 3)
    printf "T: [%s, %s, %s]\n", get("/right_camera/pose/translation/t1"),
           get("/right_camera/pose/translation/t2"), get("/right_camera/pose/translation/t3")
    print "width: 640    # the proto gives no size; the reader checks it against the images"
    print "height: 480"
  }' "$proto" > "$out/calib.yaml.tmp"
mv "$out/calib.yaml.tmp" "$out/calib.yaml"

frames=$(find "$src_abs/left/" -maxdepth 1 -iname '*.png' | wc -l)
[ "$frames" -gt 0 ] || { echo "$0: $src/left: no PNG images" >&2; exit 1; }

if [ "$poses" = 0 ]; then
  if [ -e "$out/poses.txt" ]; then
    echo "$0: $out/poses.txt exists; --no-poses needs a folder without one" >&2
    exit 1
  fi
  awk -v n="$frames" -v fps="$fps" 'BEGIN { for (i = 0; i < n; ++i) printf "%.9f\n", i / fps }' \
    > "$out/times.txt"
  echo "$out: $frames frames at $fps frames/s; no poses.txt (the stereo odometry's poses)"
  exit 0
fi

# The camera pose R = Ry(pitch) * Rx(roll) * R0 with R0 the level forward-looking camera
# (z_cam = x_world, x_cam = -y_world, y_cam = -z_world; quaternion x y z w = -0.5 0.5 -0.5 0.5).
awk -v n="$frames" -v fps="$fps" -v h="$height" -v p="$pitch" -v r="$roll" -v s="$speed" '
  # Hamilton product of (x y z w) quaternions a and b into q.
  function mul(ax, ay, az, aw, bx, by, bz, bw) {
    qw = aw * bw - ax * bx - ay * by - az * bz
    qx = aw * bx + bw * ax + ay * bz - az * by
    qy = aw * by + bw * ay + az * bx - ax * bz
    qz = aw * bz + bw * az + ax * by - ay * bx
  }
  BEGIN {
    deg = atan2(0, -1) / 180
    mul(sin(r * deg / 2), 0, 0, cos(r * deg / 2), -0.5, 0.5, -0.5, 0.5)     # Rx(roll) * R0
    mul(0, sin(p * deg / 2), 0, cos(p * deg / 2), qx, qy, qz, qw)           # Ry(pitch) * ...
    x = qx; y = qy; z = qz; w = qw
    print "# time tx ty tz qx qy qz qw: the raw left camera, made by scripts/eth-dataset.sh"
    printf "# height %s m, pitch %s deg, roll %s deg, speed %s m/s\n", h, p, r, s
    for (i = 0; i < n; ++i) {
      t = i / fps
      printf "%.9f %.6f 0 %s %.9f %.9f %.9f %.9f\n", t, s * t, h, x, y, z, w
    }
  }' > "$out/poses.txt"
awk -v n="$frames" -v fps="$fps" 'BEGIN { for (i = 0; i < n; ++i) printf "%.9f\n", i / fps }' \
  > "$out/times.txt"
echo "$out: $frames frames at $fps frames/s; camera ${height} m high, pitch ${pitch} deg," \
  "roll ${roll} deg, speed ${speed} m/s"
