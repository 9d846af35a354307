#!/usr/bin/env bash
# Installs the Debian 12 packages dynobs needs, only those that are missing. Idempotent.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libopencv-dev libopencv-contrib-dev libyaml-cpp-dev libnanoflann-dev
  libgtest-dev libbenchmark-dev
  libpcl-dev  # optional PCL baseline (issue 6); CMake skips it when absent
  # the Foxglove live view (issue 15, foxglove/): header-only; CMake skips it when absent
  libwebsocketpp-dev libasio-dev nlohmann-json3-dev
  # the fuzz build (scripts/fuzz.sh): clang, and its libFuzzer runtime (libclang_rt.fuzzer),
  # which clang only recommends
  clang libclang-rt-14-dev
  # the ROS 1 node and bag support (issue 14, docs/ros.md): Debian's ROS packages, gencpp for
  # the dynobs_msgs headers, the message definitions it reads; roscore and rosbag play for the
  # node's test, iproute2 for the network namespace it runs in (tests/ros_netns.sh)
  libroscpp-dev librosbag-dev libtf2-ros-dev libmessage-filters-dev libcv-bridge-dev catkin
  libstd-msgs-dev libgeometry-msgs-dev libsensor-msgs-dev libnav-msgs-dev
  libvisualization-msgs-dev libtf2-msgs-dev python3-genmsg python3-gencpp
  ros-std-msgs ros-geometry-msgs python3-rosmaster python3-roslaunch python3-rosbag iproute2
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo for: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
