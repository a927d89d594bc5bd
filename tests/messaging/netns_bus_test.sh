#!/bin/sh
# Runs INSIDE a private network namespace (netns_test.cc starts it with unshare -n and sets
# up multicast on loopback, docs/platform-notes.md). Nothing here can reach a real network.
#
#   netns_bus_test.sh record WORK DRIVER
#       lcm-logger records udpm while the publishing command runs and a live subscriber
#       listens; then lcm-logplayer replays the recording into a second subscriber.
#       The publishing command is $SAMPLELINE_NETNS_PUBLISH_CMD if set (for example a
#       real twin run), else the driver's scripted run. It must publish on
#       $SAMPLELINE_LCM_URL, write the log of what it published to
#       $SAMPLELINE_PUBLISHED_LOG and end with a twin status "ended".
#   netns_bus_test.sh load WORK DRIVER RATE_HZ SECONDS
#       station states at RATE_HZ, paced, for SECONDS, into a subscriber that counts them.
set -eu
mode=$1
work=$2
driver=$3
url="udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4000000"
export SAMPLELINE_LCM_URL="$url"
# Whatever happens, no background process outlives the test (the namespace would keep it).
pids=""
trap 'for p in $pids; do kill "$p" 2>/dev/null || true; done' EXIT

wait_for() {
  n=0
  while [ ! -e "$1" ]; do
    n=$((n + 1))
    if [ $n -gt 200 ]; then echo "timed out waiting for $1" >&2; exit 1; fi
    sleep 0.05
  done
}

case "$mode" in
record)
  export SAMPLELINE_PUBLISHED_LOG="$work/published.lcm"
  # Above normal priority (we are root here): lcm-logger keeps a 30-message queue, and a
  # starved logger on a loaded 2-core machine drops messages.
  nice -n -10 lcm-logger --lcm-url="$url" -f "$work/recorded.lcm" >"$work/logger.out" 2>&1 &
  logger=$!
  pids="$pids $logger"
  "$driver" listen --url "$url" --out "$work/live.txt" --ready "$work/live.ready" \
    --until-end --timeout-s 120 >"$work/live.summary" &
  live=$!
  pids="$pids $live"
  wait_for "$work/live.ready"
  # lcm-logger prints nothing when it is ready: wait until it has recorded a probe.
  "$driver" probe --url "$url" --until-nonempty "$work/recorded.lcm" >"$work/probe.out"
  if [ -n "${SAMPLELINE_NETNS_PUBLISH_CMD:-}" ]; then
    sh -c "$SAMPLELINE_NETNS_PUBLISH_CMD" >"$work/publisher.out"
  else
    "$driver" publish --url "$url" --log "$SAMPLELINE_PUBLISHED_LOG" >"$work/publisher.out"
  fi
  wait "$live"
  # Loopback delivers in microseconds; lcm-logger flushes every 100 ms.
  sleep 0.3
  kill -INT "$logger"
  wait "$logger" || true

  "$driver" listen --url "$url" --out "$work/replayed.txt" --ready "$work/replay.ready" \
    --expect-from-log "$work/recorded.lcm" --timeout-s 120 >"$work/replayed.summary" &
  replay=$!
  pids="$pids $replay"
  wait_for "$work/replay.ready"
  lcm-logplayer --lcm-url="$url" "$work/recorded.lcm" >"$work/logplayer.out" 2>&1
  wait "$replay"

  # The publisher's own log, stamped in simulated time: lcm-logplayer reads our writer's
  # files too; at --speed=1000 the 14 simulated minutes of the scripted run take ~1 s.
  "$driver" listen --url "$url" --out "$work/own_replayed.txt" --ready "$work/own.ready" \
    --expect-from-log "$SAMPLELINE_PUBLISHED_LOG" --timeout-s 120 >"$work/own_replayed.summary" &
  own=$!
  pids="$pids $own"
  wait_for "$work/own.ready"
  lcm-logplayer --speed=1000 --lcm-url="$url" "$SAMPLELINE_PUBLISHED_LOG" \
    >"$work/logplayer_own.out" 2>&1
  wait "$own"
  ;;
load)
  rate=$4
  seconds=$5
  "$driver" listen --url "$url" --out "$work/load.txt" --ready "$work/load.ready" \
    --until-end --timeout-s $((seconds + 60)) >"$work/load.summary" &
  listener=$!
  pids="$pids $listener"
  wait_for "$work/load.ready"
  "$driver" load --url "$url" --rate "$rate" --seconds "$seconds" >"$work/load_publisher.out"
  wait "$listener"
  ;;
*)
  echo "unknown mode $mode" >&2
  exit 64
  ;;
esac
