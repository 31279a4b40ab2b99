#!/bin/sh
# Runs a command inside a new private network namespace whose loopback carries multicast: the only
# place tests use LCM's udpm transport (DESIGN.md's network rule). Needs root or user namespaces.
set -e
exec unshare -n sh -c 'ip link set lo up && ip route add 224.0.0.0/4 dev lo && exec "$@"' in_netns "$@"
