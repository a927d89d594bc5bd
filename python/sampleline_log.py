#!/usr/bin/env python3
"""Reads a sampleline LCM log into rows, one table per channel (issue #15).

Uses only the Python standard library and the message types that `lcm-gen -p` generates
from messaging/types/*.lcm at build time (build/python/sampleline_lcm; Debian 12 has no
python3-lcm, and none is needed). The log is untrusted input, read with the same caps as
the C++ reader (messaging/log_file.h): a record's lengths are checked against the caps and
against what is left of the file before anything is read, a cut-short end is reported.

As a program:
    PYTHONPATH=build/python python3 python/sampleline_log.py LOG --out DIR
writes DIR/<CHANNEL>.csv (a header of field names, one row per message; arrays and
nested messages as JSON) and prints one line per channel. As a module:
    log = read_log("run.lcmlog")
    log.rows["SAMPLELINE_CYCLE"][0]["n_classes"]
"""

import argparse
import csv
import json
import math
import os
import struct
import sys

import sampleline_lcm

EVENTLOG_MAGIC = 0xEDA1DA01
HEADER = struct.Struct(">IqqII")  # magic, event number, timestamp, channel and data lengths
MAX_CHANNEL_BYTES = 255           # LogReadLimits in messaging/log_file.h
MAX_DATA_BYTES = 16 << 20
DEFAULT_PREFIX = "SAMPLELINE_"

# Every top-level type of the catalogue (messaging/README.md), found by its fingerprint.
TYPES = {
    t._get_packed_fingerprint(): t
    for t in (sampleline_lcm.primary_cut_t, sampleline_lcm.vezin_phase_t,
              sampleline_lcm.vezin_cut_t, sampleline_lcm.increment_result_t,
              sampleline_lcm.cycle_summary_t, sampleline_lcm.station_state_t,
              sampleline_lcm.pile_profile_t, sampleline_lcm.alarm_t,
              sampleline_lcm.twin_status_t)
}


class Log:
    """What a log held: rows per channel, and what could not be read."""

    def __init__(self):
        self.records = 0
        self.rows = {}            # channel -> list of dicts (field -> value)
        self.other_channels = 0   # records outside the prefix, skipped
        self.unreadable = 0       # records under the prefix that do not decode
        self.problems = []        # located descriptions of what was wrong
        self.truncated = False
        self.skipped_bytes = 0


def to_plain(value):
    """A decoded LCM value as plain Python data (nested messages as dicts)."""
    if isinstance(value, (list, tuple)):
        return [to_plain(v) for v in value]
    if hasattr(value, "__slots__"):
        return {name: to_plain(getattr(value, name)) for name in value.__slots__}
    if isinstance(value, bytes):
        return value.decode("utf-8", "replace")
    return value


def decode(data):
    """The message as a dict, or raises ValueError saying why it is unreadable."""
    message_type = TYPES.get(bytes(data[:8]))
    if message_type is None:
        raise ValueError("unknown fingerprint %s" % bytes(data[:8]).hex())
    try:
        message = message_type.decode(bytes(data))
        size = len(message.encode())
    except (struct.error, ValueError, AssertionError, IndexError, TypeError) as e:
        raise ValueError("%s does not decode: %s" % (message_type.__name__, e)) from None
    if size != len(data):  # truncated strings or trailing bytes
        raise ValueError("%s of %d bytes decodes to %d" % (message_type.__name__, len(data), size))
    row = {"type": message_type.__name__}
    row.update(to_plain(message))
    return row


def read_log(path, prefix=DEFAULT_PREFIX):
    log = Log()
    size = os.path.getsize(path)
    with open(path, "rb") as f:
        at = 0
        while at < size:
            f.seek(at)
            head = f.read(HEADER.size)
            if len(head) >= 4 and struct.unpack(">I", head[:4])[0] != EVENTLOG_MAGIC:
                # Not a record here: skip to the next sync word, as the C++ reader does.
                f.seek(at + 1)
                rest = f.read()
                found = rest.find(struct.pack(">I", EVENTLOG_MAGIC))
                skip = 1 + (found if found >= 0 else len(rest))
                log.skipped_bytes += skip
                log.problems.append("%d byte(s) that are no record at byte %d" % (skip, at))
                at += skip
                continue
            if len(head) < HEADER.size:
                log.truncated = True
                log.problems.append("record %d at byte %d: the file ends inside its header"
                                    % (log.records + 1, at))
                break
            _, _, timestamp, channel_len, data_len = HEADER.unpack(head)
            left = size - at - HEADER.size
            if channel_len + data_len > left:
                log.truncated = True
                log.problems.append("record %d at byte %d: promises %d bytes, %d left"
                                    % (log.records + 1, at, channel_len + data_len, left))
                break
            at += HEADER.size + channel_len + data_len
            log.records += 1
            if channel_len == 0 or channel_len > MAX_CHANNEL_BYTES or data_len > MAX_DATA_BYTES:
                log.problems.append("record %d: over the size caps" % log.records)
                continue
            channel = f.read(channel_len).decode("utf-8", "replace")
            if not channel.startswith(prefix):
                log.other_channels += 1
                continue
            data = f.read(data_len)
            try:
                row = decode(data)
            except ValueError as e:
                log.unreadable += 1
                log.problems.append("record %d on %s: %s" % (log.records, channel, e))
                continue
            row["log_timestamp_us"] = timestamp
            log.rows.setdefault(channel, []).append(row)
    return log


def cell(value):
    if isinstance(value, (list, dict)):
        return json.dumps(value, allow_nan=True)
    if isinstance(value, float) and math.isnan(value):
        return "nan"
    return value


def write_csv(log, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    for channel, rows in sorted(log.rows.items()):
        with open(os.path.join(out_dir, channel + ".csv"), "w", newline="") as f:
            writer = csv.writer(f)
            fields = list(rows[0].keys())
            writer.writerow(fields)
            for row in rows:
                writer.writerow([cell(row.get(name)) for name in fields])


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("log", help="LCM log written by the twin or lcm-logger")
    parser.add_argument("--out", help="folder for one CSV per channel")
    parser.add_argument("--prefix", default=DEFAULT_PREFIX, help="channel prefix")
    args = parser.parse_args(argv)
    try:
        log = read_log(args.log, args.prefix)
    except OSError as e:
        print("error: %s" % e, file=sys.stderr)
        return 2
    for channel, rows in sorted(log.rows.items()):
        print("%-36s %8d %s" % (channel, len(rows), rows[0]["type"]))
    print("%d record(s), %d on other channels, %d could not be read%s"
          % (log.records, log.other_channels, log.unreadable,
             ", cut short" if log.truncated else ""))
    for problem in log.problems[:10]:
        print("  " + problem)
    if args.out:
        write_csv(log, args.out)
    if not log.rows:
        return 2  # nothing of ours: not a sampleline recording
    return 1 if log.truncated or log.unreadable or log.skipped_bytes else 0


if __name__ == "__main__":
    sys.exit(main())
