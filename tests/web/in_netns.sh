#!/bin/sh
# Runs a command inside a private network namespace with only a multicast-capable
# loopback (docs/platform-notes.md): LCM's udpm:// and the dashboard's HTTP never leave it.
# Needs root (or CAP_SYS_ADMIN) for unshare -n.
set -e
exec unshare -n sh -c 'ip link set lo up && ip link set lo multicast on &&
  ip route add 224.0.0.0/4 dev lo && exec "$@"' in_netns "$@"
