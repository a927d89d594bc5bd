#!/bin/sh
# Runs inside a private network namespace (netns_test.cc): issue #17's two-datagram
# reproducer and 2000 random datagrams at a udpm subscriber (our receiver), then liblcm's
# sender publishes a short and a fragmented message that must arrive intact.
# Usage: netns_udpm_test.sh PROBE WORKDIR
set -eu
probe=$1
work=$2
url='udpm://239.255.76.67:7667?ttl=0'
"$probe" listen "$url" 20 "$work/listen.txt" &
listener=$!
i=0
while ! grep -q '^ready' "$work/listen.txt" 2>/dev/null; do
  i=$((i + 1)); [ $i -gt 100 ] && { echo "listener never ready"; exit 1; }
  sleep 0.05
done
python3 - <<'PY'
import random, socket, struct, time
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
s.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, 0)
to = ("239.255.76.67", 7667)
# issue 17, item 1: crashed liblcm's receive thread.
s.sendto(struct.pack(">IIIIHH", 0x4C433033, 7, 1000, 0, 0, 2) + b"SAMPLELINE_CYCLE\0" + b"A" * 100, to)
s.sendto(struct.pack(">IIIIHH", 0x4C433033, 7, 1000, 0xFFFFFFF0, 1, 2) + b"A" * 100, to)
time.sleep(0.2)  # both reach the receiver before the flood
rng = random.Random(17)
for i in range(2000):
    if i % 100 == 0:
        time.sleep(0.005)  # paced, so that the socket buffer does not drop them
    magic = rng.choice([0x4C433032, 0x4C433033, rng.getrandbits(32)])
    s.sendto(struct.pack(">I", magic) + bytes(rng.getrandbits(8) for _ in range(rng.randrange(0, 60))), to)
PY
"$probe" publish "$url"
wait $listener
echo "listener_exit $?" >> "$work/listen.txt"
