#!/usr/bin/env bash
# The RViz picture of docs/ros.md: a rendered scenario's bag played through dynobs_node, shown in
# RViz (ros/rviz/dynobs.rviz) under Xvfb, and the screen grabbed at SECONDS into the playback.
#   scripts/ros-screenshot.sh [OUT.png] [SECONDS] [SCENARIO]
# Needs the node built (build/) and Debian's rviz, xvfb and imagemagick. Everything runs in a
# network namespace of its own (as tests/ros_netns.sh), so no ROS server is reachable from
# outside; the picture is written to OUT.png (default docs/images/ros-rviz.png).
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(realpath -m "${1:-docs/images/ros-rviz.png}")
at=${2:-3.5}
scenario=${3:-scenarios/02_corridor_approach_overtake.yaml}
work=$(mktemp -d /tmp/dynobs-rviz.XXXXXX)
trap 'rm -rf "$work"' EXIT
build/dynobs sim "$scenario" --out "$work/sim" --bag "$work/scene.bag" --no-gt-images >/dev/null
inner() {
  set -euo pipefail
  ip link set lo up
  export ROS_MASTER_URI=http://127.0.0.1:11311 ROS_IP=127.0.0.1 ROS_HOME="$work" \
         ROS_LOG_DIR="$work/log" DISPLAY=:99
  Xvfb :99 -screen 0 1400x900x24 -nolisten tcp >"$work/xvfb.log" 2>&1 &
  roscore >"$work/roscore.log" 2>&1 &
  sleep 3
  build/dynobs_node left/image_rect:=/stereo/left/image_rect \
    right/image_rect:=/stereo/right/image_rect left/camera_info:=/stereo/left/camera_info \
    right/camera_info:=/stereo/right/camera_info _world_frame:=world >"$work/node.log" 2>&1 &
  rviz -d ros/rviz/dynobs.rviz >"$work/rviz.log" 2>&1 &
  sleep 8  # RViz on software OpenGL takes a while to start
  rosbag play --quiet -d 1 "$work/scene.bag" >"$work/play.log" 2>&1 &
  sleep "$(echo "1 + $at" | bc)"
  import -window root "$out"
  kill %5 %4 %3 %2 %1 2>/dev/null || true
  wait 2>/dev/null || true
}
export -f inner
export work out at
unshare -rn bash -c inner
echo "ros-screenshot: $out"
