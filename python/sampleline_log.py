#!/usr/bin/env python3
"""Reads a sampleline LCM log into rows, one table per channel (issue #15).

Uses only the Python standard library and the message types that `lcm-gen -p` generates
from messaging/types/*.lcm at build time (build/python/sampleline_lcm; Debian 12 has no
python3-lcm, and none is needed). The log is untrusted input, framed as the C++ reader
frames it (lcm_eventlog.py, after messaging/log_file.cc): lengths are checked against the
caps and what is left of the file before anything is read, garbage is skipped in one pass,
a cut-short end is reported.

As a program:
    PYTHONPATH=build/python python3 python/sampleline_log.py LOG --out DIR
writes one CSV per channel into DIR (a header of field names, one row per message; arrays
and nested messages as JSON), named from the channel by channel_files.py (SAMPLELINE_CYCLE
-> SAMPLELINE_CYCLE.csv; any other byte as %XX), and prints one line per channel. Rows are
written as they are read: memory does not grow with the log. Exit status, as the C++
commands that read a log (twin/cli/command_support.h): 0 a whole recording; 1 a recording
that is damaged, cut short, has messages that do not decode or lacks the twin's end; 2 not
a sampleline recording, a file that cannot be read, or bad arguments; 3 an internal error.
As a module:
    log = read_log("run.lcmlog")     # every row in memory
    log.rows["SAMPLELINE_CYCLE"][0]["n_classes"]
"""

import argparse
import os
import struct
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # the modules beside this one
import channel_files  # noqa: E402
import lcm_eventlog  # noqa: E402

import sampleline_lcm  # noqa: E402

DEFAULT_PREFIX = "SAMPLELINE_"
EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT, EXIT_INTERNAL = 0, 1, 2, 3
MAX_PROBLEMS_KEPT = 10
# Distinct channels counted by name: a log of a million one-record channels is counted in
# bounded memory (messaging/decoder.h counts as many).
MAX_COUNTED_CHANNELS = channel_files.MAX_CHANNEL_FILES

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
    """What a log held: counts per channel, and what could not be read."""

    def __init__(self):
        self.records = 0          # records read (over-cap ones are damage)
        self.rows = {}            # channel (str) -> list of dicts (read_log only)
        self.counts = {}          # channel (str) -> [rows, type of the first], capped
        self.uncounted = 0        # messages on channels past MAX_COUNTED_CHANNELS
        self.other_channels = 0   # records outside the prefix, skipped
        self.unreadable = 0       # records under the prefix that do not decode
        self.problems = []        # the first MAX_PROBLEMS_KEPT, located
        self.damage = lcm_eventlog.Damage()
        self.file_bytes = 0
        self.starts_with_record = False
        self.has_status = False   # a twin_status_t was read
        self.ended = False        # ... with state "ended"

    @property
    def truncated(self):
        return self.damage.truncated

    @property
    def skipped_bytes(self):
        return self.damage.skipped_bytes

    def problem(self, text):
        if len(self.problems) < MAX_PROBLEMS_KEPT:
            self.problems.append(text)


def channel_text(channel):
    """A channel's bytes as str, undone byte for byte (invalid UTF-8 as surrogates)."""
    return channel.decode("utf-8", "surrogateescape")


def printable(text):
    """`text` for a terminal: one line, non-printable characters escaped."""
    return text.encode("unicode_escape", "backslashreplace").decode("ascii")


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
    except (struct.error, ValueError, AssertionError, IndexError, TypeError,
            OverflowError, MemoryError) as e:
        raise ValueError("%s does not decode: %s" % (message_type.__name__, e)) from None
    if size != len(data):  # truncated strings or trailing bytes
        raise ValueError("%s of %d bytes decodes to %d" % (message_type.__name__, len(data), size))
    row = {"type": message_type.__name__}
    row.update(to_plain(message))
    return row


def iter_messages(path, prefix=DEFAULT_PREFIX, log=None):
    """Yields (channel, row) for each message under `prefix` that decodes; `log` (a Log)
    counts everything else. Raises OSError if the file cannot be read."""
    log = log if log is not None else Log()
    ours = prefix.encode("utf-8", "surrogateescape")
    with lcm_eventlog.EventLogReader(path) as reader:
        log.damage = reader.damage
        log.file_bytes = reader.file_bytes
        log.starts_with_record = reader.starts_with_record
        for record in reader.records():
            log.records += 1
            if not record.channel.startswith(ours):
                log.other_channels += 1
                continue
            channel = channel_text(record.channel)
            try:
                row = decode(record.data)
            except ValueError as e:
                log.unreadable += 1
                log.problem("%s on %s: %s" % (lcm_eventlog.where(record.index, record.offset),
                                              printable(channel), e))
                continue
            if row["type"] == "twin_status_t":
                log.has_status = True
                log.ended = log.ended or row["state"] == sampleline_lcm.twin_status_t.STATE_ENDED
            row["log_timestamp_us"] = record.timestamp_us
            if channel in log.counts or len(log.counts) < MAX_COUNTED_CHANNELS:
                log.counts.setdefault(channel, [0, row["type"]])[0] += 1
            else:
                log.uncounted += 1
            yield channel, row


def read_log(path, prefix=DEFAULT_PREFIX):
    """Every message of the log, in memory: log.rows[channel] is a list of dicts."""
    log = Log()
    for channel, row in iter_messages(path, prefix, log):
        log.rows.setdefault(channel, []).append(row)
    return log


def assess(log, path, prefix):
    """(exit status, why) of what was read, as messaging/replay.cc's AssessRecording."""
    name = "\"%s\"" % printable(path)
    if log.file_bytes == 0:
        return EXIT_BAD_INPUT, name + " is empty (0 bytes): not an LCM log"
    if not log.starts_with_record:
        return EXIT_BAD_INPUT, name + " is not an LCM log: it does not start with the event-log " \
            "sync word \\xed\\xa1\\xda\\x01"
    under_prefix = log.unreadable + log.uncounted + sum(n for n, _ in log.counts.values())
    if under_prefix == 0 and not log.damage.truncated:
        return EXIT_BAD_INPUT, "%s is an LCM log of %d record(s) with no channel under the " \
            "prefix %s: not a sampleline recording" % (name, log.records, printable(prefix))
    missing = []
    if log.damage.damaged():
        missing.append("the log is damaged (%d byte(s) skipped, %d bad header(s), %d record(s) "
                       "over a cap%s; first: %s)" % (
                           log.damage.skipped_bytes, log.damage.bad_headers,
                           log.damage.oversize_records,
                           ", cut short" if log.damage.truncated else "",
                           log.damage.first_problem))
    if log.unreadable:
        missing.append("%d message(s) under %s could not be read" % (log.unreadable,
                                                                     printable(prefix)))
    if log.has_status and not log.ended:
        missing.append("the twin's end-of-run status (state \"ended\") is not in it")
    if missing:
        return EXIT_FAILED, "recording incomplete: " + "; ".join(missing)
    return EXIT_OK, ""


class OutputError(Exception):
    """Writing the CSVs failed (disk full, permissions): the conversion did not complete."""


def convert(path, prefix, out_dir):
    """Reads the log, writing CSVs into out_dir (if given); returns the Log. Raises OSError
    if the log cannot be read, OutputError if the CSVs cannot be written."""
    log = Log()
    log.refused_rows = 0
    if not out_dir:
        for _ in iter_messages(path, prefix, log):
            pass
        return log
    try:
        files = channel_files.ChannelFiles(out_dir)
    except OSError as e:  # a bad --out: bad input, like an unreadable log
        raise OSError("cannot use --out %s as the output folder: %s" % (out_dir, e)) from None
    try:
        for channel, row in iter_messages(path, prefix, log):
            try:
                written = files.write(channel.encode("utf-8", "surrogateescape"), row)
            except OSError as e:
                raise OutputError(str(e)) from None
            if not written:
                log.problem("%s: past %d channels, not written" % (
                    printable(channel), channel_files.MAX_CHANNEL_FILES))
    finally:
        try:
            files.close()
        except OSError as e:
            raise OutputError(str(e)) from None
    log.refused_rows = files.refused_rows
    return log


def report(log):
    for channel, (rows, first_type) in sorted(log.counts.items()):
        print("%-36s %8d %s" % (printable(channel), rows, first_type))
    if log.uncounted:
        print("%-36s %8d (channels past the first %d)" % ("...", log.uncounted,
                                                          MAX_COUNTED_CHANNELS))
    print("%d record(s), %d on other channels, %d could not be read%s"
          % (log.records, log.other_channels, log.unreadable,
             ", cut short" if log.truncated else ""))
    for problem in log.problems:
        print("  " + problem)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("log", help="LCM log written by the twin or lcm-logger")
    parser.add_argument("--out", help="folder for one CSV per channel")
    parser.add_argument("--prefix", default=DEFAULT_PREFIX, help="channel prefix")
    args = parser.parse_args(argv)  # exits 2 on bad arguments
    try:
        try:
            log = convert(args.log, args.prefix, args.out)
        except OutputError as e:
            print("error: writing the CSVs into %s failed: %s" % (printable(args.out),
                                                                 printable(str(e))),
                  file=sys.stderr)
            return EXIT_FAILED
        except OSError as e:
            print("error: %s" % printable(str(e)), file=sys.stderr)
            return EXIT_BAD_INPUT
        report(log)
        status, why = assess(log, args.log, args.prefix)
        if log.refused_rows:
            status = max(status, EXIT_FAILED)
            why = (why + "; " if why else "") + "%d row(s) on channels past the cap of %d not " \
                "written" % (log.refused_rows, channel_files.MAX_CHANNEL_FILES)
        if why:
            print(("error: " if status == EXIT_BAD_INPUT else "") + why, file=sys.stderr)
        return status
    except Exception as e:  # noqa: BLE001 - a bug of ours, said as one, no traceback
        print("internal error: %s: %s" % (type(e).__name__, printable(str(e))), file=sys.stderr)
        return EXIT_INTERNAL


if __name__ == "__main__":
    sys.exit(main())
