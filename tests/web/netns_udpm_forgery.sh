#!/bin/sh
# Runs inside a private network namespace (dashboard_udpm_netns_test.cc): a dashboard on
# udpm, 200 forged station states on invented channels (issue 33 finding 4: 64 were enough
# to lock the real run's channels out), then a genuine scripted run while a forger keeps
# sending extreme sequence numbers; then the dashboard's counters and snapshot.
# Usage: netns_udpm_forgery.sh WORKDIR DASHBOARD PROBE DRIVER
set -eu
work=$1
dashboard=$2
probe=$3
driver=$4
url='udpm://239.255.76.67:7667?ttl=0'
port=18733  # the namespace is ours: no other listener
"$dashboard" --lcm-url "$url" --port $port > "$work/dashboard.out" 2>&1 &
dash=$!
trap 'kill $dash 2>/dev/null || true' EXIT
fetch() {
  python3 -c "import sys, urllib.request; sys.stdout.write(urllib.request.urlopen('http://127.0.0.1:$port$1', timeout=5).read().decode())"
}
i=0
until fetch /stats.json > /dev/null 2>&1; do
  i=$((i + 1)); [ $i -gt 100 ] && { echo "dashboard never served"; exit 1; }
  sleep 0.05
done
# The dashboard's resident memory before the attack, and `/` probed every 100 ms, each
# within 1 s, until the run has ended (at most 600 probes): the slowest answer and how many
# failed, in probes.txt.
rss_kb() { awk -v k="$1:" '$1 == k { print $2 }' "/proc/$dash/status"; }
rss_kb VmRSS > "$work/rss_before_kb.txt"
python3 - "$port" "$work" <<'PROBE' &
import os, sys, time, urllib.request
port, work = sys.argv[1], sys.argv[2]
count = failed = 0
slowest = 0.0
while count < 600 and not os.path.exists(os.path.join(work, 'stop')):
    start = time.monotonic()
    try:
        with urllib.request.urlopen(f'http://127.0.0.1:{port}/', timeout=1) as answer:
            answer.read()
            ok = answer.status == 200
    except Exception:
        ok = False
    slowest = max(slowest, time.monotonic() - start)
    count += 1
    failed += 0 if ok else 1
    time.sleep(0.1)
with open(os.path.join(work, 'probes.txt'), 'w') as out:
    out.write(f'{count} {failed} {slowest:.3f}\n')
PROBE
prober=$!
# First the lock-out: 200 invented channels, every one numbered 0.
"$probe" forge 239.255.76.67 7667 200 0
sleep 0.2
# Then the genuine run, and during it a forger numbering 8.8e18 (a gap of 8.8e18 at the
# old decoder, and a number far ahead of the run's).
"$probe" forge 239.255.76.67 7667 300 8800000000000000000 > "$work/forger.out" &
forger=$!
"$driver" publish --url "$url" --log "$work/genuine.lcm" --cycles 2 > "$work/driver.out"
wait $forger
sleep 0.5  # the last datagrams through the dashboard's hub
fetch /stats.json > "$work/stats.json"
fetch /snapshot.json > "$work/snapshot.json"
touch "$work/stop"
wait $prober
rss_kb VmHWM > "$work/rss_peak_kb.txt"
