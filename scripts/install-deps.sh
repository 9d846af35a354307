#!/usr/bin/env bash
# Installs the Debian 12 packages dynobs needs, only those that are missing, then the npm
# packages of tools/ros2-reference (npm ci from its package-lock.json) when its node_modules is
# missing or older than the lock file. Idempotent.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

packages=(
  build-essential cmake pkg-config
  lld  # the linker CMake picks where present (cmake/CompilerOptions.cmake): 3-4x faster links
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
  # MCAP recordings (issue 15, ros2/): the lz4 and zstd chunk compressions
  liblz4-dev libzstd-dev
  # the ROS 2 / MCAP reference tooling (issue 15, tools/ros2-reference): Node.js (Debian 12 has
  # 18) and npm for its npm packages
  nodejs npm
)

missing=()
for p in "${packages[@]}"; do
  case "$p" in
    # a Node.js from elsewhere (NodeSource's nodejs bundles npm and conflicts with Debian's npm)
    nodejs) command -v node >/dev/null && continue ;;
    npm) command -v npm >/dev/null && continue ;;
  esac
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "install-deps: need root or sudo for: ${missing[*]}" >&2; exit 1; }
    sudo="sudo"
  fi
  echo "install-deps: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# tools/ros2-reference: npm ci (exact versions from package-lock.json, no install scripts) when
# node_modules is missing or older than the lock file. npm writes node_modules/.package-lock.json
# last, so its age is that of the install.
ref="$repo/tools/ros2-reference"
if [ -f "$ref/package-lock.json" ]; then
  stamp="$ref/node_modules/.package-lock.json"
  if [ ! -f "$stamp" ] || [ "$ref/package-lock.json" -nt "$stamp" ]; then
    echo "install-deps: npm ci in tools/ros2-reference"
    (cd "$ref" && npm ci --ignore-scripts --no-audit --no-fund --loglevel=error)
  fi
fi
