"""Crafted LCM logs for the readers' tests, built at test time (none is stored).

`record()` frames one event as LogWriter does (messaging/log_file.cc); `message()` encodes
a real message of the catalogue with the generated types; `CRAFTED` names byte strings of
hostile and damaged logs, each one edge of the framing rules (lcm_eventlog.py).
"""

import struct

import lcm_eventlog
import sampleline_lcm

HEADER = struct.Struct(">4sqqii")
INT64_MIN, INT64_MAX = -(1 << 63), (1 << 63) - 1


def record(channel, data, event_number=0, timestamp_us=0, channel_len=None, data_len=None):
    """One record; `channel_len`/`data_len` override the true lengths (forged headers)."""
    channel = channel.encode() if isinstance(channel, str) else channel
    return HEADER.pack(lcm_eventlog.EVENTLOG_MAGIC, event_number, timestamp_us,
                       len(channel) if channel_len is None else channel_len,
                       len(data) if data_len is None else data_len) + channel + data


def message(kind="cycle", seq=0):
    """An encoded message: a cycle summary of 2 classes, or the twin's end-of-run status."""
    if kind == "cycle":
        m = sampleline_lcm.cycle_summary_t()
        m.seq, m.cycle, m.n_classes = seq, 0, 2
        for field in ("lot_kg", "sample_kg", "reject_kg", "lost_kg", "extraction_pct"):
            setattr(m, field, [0.5, 1.5])
    elif kind == "station":
        m = sampleline_lcm.station_state_t()
        m.seq, m.station, m.mode_name = seq, "vezin", "idle"
    else:
        m = sampleline_lcm.twin_status_t()
        m.seq, m.state, m.state_name = seq, sampleline_lcm.twin_status_t.STATE_ENDED, "ended"
    return m.encode()


def clean_log(n, garbage=b""):
    """n cycle summaries and the end status, each after `garbage`."""
    out = b"".join(garbage + record("SAMPLELINE_CYCLE", message("cycle", i), i, 1000 * i)
                   for i in range(n))
    return out + garbage + record("SAMPLELINE_STATUS", message("status", n), n, 1000 * n)


def _crafted():
    cycle, status = message("cycle"), message("status", 1)
    good = record("SAMPLELINE_CYCLE", cycle) + record("SAMPLELINE_STATUS", status, 1, 5)
    window = lcm_eventlog.WINDOW_BYTES
    logs = {
        "clean": clean_log(3),
        "empty": b"",
        "text": b"not a log\n",
        "garbage_before_each": clean_log(20, b"\x00"),
        "garbage_first": b"xyz" + good,
        "trailing_short_garbage": good + b"\x00\x01",
        "cut_in_sync_word": good + lcm_eventlog.EVENTLOG_MAGIC[:3],
        "cut_in_header": good + record("SAMPLELINE_CYCLE", cycle)[:20],
        "cut_in_body": good + record("SAMPLELINE_CYCLE", cycle)[:-3],
        "data_length_2g": record("SAMPLELINE_CYCLE", b"x", data_len=0x7FFFFFFF),
        "channel_length_0": record("", cycle, channel_len=0) + good,
        "channel_length_negative": record("SAMPLELINE_CYCLE", cycle, channel_len=-1) + good,
        "data_length_negative": record("SAMPLELINE_CYCLE", cycle, data_len=-5) + good,
        "channel_256_bytes": record("SAMPLELINE_" + "C" * 245, cycle) + good,
        "data_over_16_mib": record("SAMPLELINE_CYCLE", bytes((16 << 20) + 1)) + good,
        "sync_flood": lcm_eventlog.EVENTLOG_MAGIC * 2000 + good,
        "timestamps_extreme": record("SAMPLELINE_CYCLE", cycle, INT64_MIN, INT64_MIN)
        + record("SAMPLELINE_STATUS", status, INT64_MAX, INT64_MAX),
        "message_cut_short": record("SAMPLELINE_CYCLE", cycle[:-1]) + good,
        "message_trailing_byte": record("SAMPLELINE_CYCLE", cycle + b"\x00") + good,
        "message_wrong_type": record("SAMPLELINE_CYCLE", b"\x01" * 8 + cycle[8:]) + good,
        "other_channels_only": record("OTHER", cycle) + record("/etc/passwd", cycle),
        "hostile_channels": record("SAMPLELINE_STATE_/../../escaped", message("station"))
        + record("SAMPLELINE_STATE_\x00nul", message("station"))
        + record(b"SAMPLELINE_STATE_\xff\xfe", message("station"))
        + record("SAMPLELINE_STATE_" + "s" * 238, message("station")) + good,
    }
    # A sync word straddling the reader's window (and the C++ reader's 64 KiB chunk).
    for before in (window - 3, window - 2, window - 1, window, window + 1):
        logs["garbage_%d" % before] = bytes(before) + good
    return logs


CRAFTED = _crafted()
