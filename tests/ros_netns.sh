#!/bin/sh
# Runs a ROS test (its arguments) inside a network namespace of its own with only the loopback
# interface up, so that the roscore, node and players it starts cannot be reached from another
# host: Debian's rosmaster and roscpp's XML-RPC servers listen on every address whatever ROS_IP
# says. Where the system allows no user namespace (unshare -rn fails), the test runs as it is,
# on 127.0.0.1 (ROS_IP), and says so.
if unshare -rn true 2>/dev/null; then
  exec unshare -rn sh -c 'ip link set lo up && exec "$@"' ros_netns "$@"
fi
echo "ros_netns.sh: no network namespace here (unshare -rn failed): running on the host's" \
     "loopback; the ROS servers may listen on every address while the test runs" >&2
exec "$@"
