#!/usr/bin/env python3
"""Writes the seed corpora and issue #17's reproducers of the messaging fuzz targets.

    PYTHONPATH=build/python python3 tests/fuzz/messaging/make_corpus.py

Valid messages come from the lcm-gen -p types (the same .lcm files as the C++ side); the
files are committed, so the fuzz runs do not need Python.
"""

import os
import struct

import sampleline_lcm as t

HERE = os.path.dirname(os.path.abspath(__file__))
CORPUS = os.path.join(HERE, "..", "corpus")
REGRESSIONS = os.path.join(HERE, "..", "regressions")
MAGIC = 0xEDA1DA01


def write(folder, target, name, data):
    d = os.path.join(folder, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


def messages():
    """(channel, message) of one small cycle, in the order the twin publishes."""
    seq = iter(range(1000))
    cut = t.primary_cut_t()
    cut.utime, cut.seq, cut.cycle, cut.direction = 11000000, next(seq), 0, 1
    cut.start_s, cut.enter_s, cut.leave_s, cut.end_s = 10.0, 10.6, 11.4, 12.0
    cut.speed_enter_m_per_s = cut.speed_leave_m_per_s = 0.45
    cut.n_classes, cut.increment_kg, cut.increment_total_kg = 2, [1.0, 2.0], 3.0
    out = [("SAMPLELINE_PRIMARY_CUT", cut)]
    for phase, at in ((0, 130.0), (1, 250.0), (2, 251.5)):
        p = t.vezin_phase_t()
        p.utime, p.seq, p.cycle, p.phase = int(at * 1e6), next(seq), 0, phase
        p.phase_name = ["start", "stop", "park"][phase]
        p.park_angle_rad = 3.1 if phase == 2 else 0.0
        out.append(("SAMPLELINE_VEZIN_PHASE", p))
        if phase == 0:
            for i in range(2):
                c = t.vezin_cut_t()
                c.utime, c.seq, c.cycle, c.index = int((136 + i) * 1e6), next(seq), 0, i
                c.enter_s, c.leave_s, c.speed_m_per_s = 136.0 + i, 136.2 + i, 0.45
                r = t.increment_result_t()
                r.utime, r.seq, r.cycle, r.index, r.n_classes = c.utime, next(seq), 0, i, 2
                r.fed_kg, r.sample_kg, r.reject_kg = [0.5, 1.0], [0.05, 0.1], [0.45, 0.9]
                r.extraction_pct, r.has_extraction, r.sample_total_kg = [10.0, 10.0], True, 0.15
                out += [("SAMPLELINE_VEZIN_CUT", c), ("SAMPLELINE_INCREMENT", r)]
    s = t.station_state_t()
    s.utime, s.seq, s.station, s.position, s.speed, s.mode, s.mode_name = (
        1, next(seq), "vezin", 0.5, 0.45, 2, "running")
    out.append(("SAMPLELINE_STATE_VEZIN", s))
    pile = t.pile_profile_t()
    pile.utime, pile.seq, pile.belt, pile.first_cell_m, pile.cell_length_m = 2, next(seq), "sample_belt_1", 0.0, 0.1
    pile.model_cells, pile.cells_merged, pile.n_cells, pile.n_classes = 2, 1, 2, 2
    pile.cells_kg, pile.total_kg = [[1.0, 2.0], [3.0, 4.0]], 10.0
    out.append(("SAMPLELINE_PILE_SAMPLE_BELT_1", pile))
    alarm = t.alarm_t()
    alarm.utime, alarm.seq, alarm.rule, alarm.severity, alarm.severity_name = 3, next(seq), "belt_stop", 2, "alarm"
    alarm.text = "belt 1 stopped"
    f = t.figure_t()
    f.name, f.value = "belt", 1.0
    alarm.n_figures, alarm.figures = 1, [f]
    out.append(("SAMPLELINE_ALARM", alarm))
    summary = t.cycle_summary_t()
    summary.utime, summary.seq, summary.cycle = 251500000, next(seq), 0
    summary.primary_cut_s, summary.vezin_start_s, summary.vezin_stop_s = 10.0, 130.0, 250.0
    summary.vezin_park_s, summary.park_angle_rad = 251.5, 3.1
    summary.pile_head_s, summary.pile_tail_s, summary.increments = 135.4, 145.9, 2
    summary.n_classes = 2
    summary.lot_kg, summary.sample_kg, summary.reject_kg = [1.0, 2.0], [0.1, 0.2], [0.9, 1.8]
    summary.lost_kg, summary.extraction_pct = [0.0, 0.0], [10.0, 10.0]
    summary.has_extraction, summary.sample_total_kg = True, 0.3
    check = t.check_result_t()
    check.rule, check.verdict, check.verdict_name, check.text, check.cycle = "min_increments", 2, "fail", "2 < 7", 0
    check.n_figures, check.figures = 1, [f]
    summary.n_checks, summary.checks = 1, [check]
    out.append(("SAMPLELINE_CYCLE", summary))
    status = t.twin_status_t()
    status.utime, status.seq, status.state, status.state_name = 252000000, next(seq), 2, "ended"
    out.append(("SAMPLELINE_STATUS", status))
    return out


def record(event, timestamp, channel, data, channel_len=None, data_len=None):
    c = channel.encode()
    return struct.pack(">Iqqii", MAGIC, event, timestamp,
                       len(c) if channel_len is None else channel_len,
                       len(data) if data_len is None else data_len) + c + data


def log_of(msgs):
    return b"".join(record(i, m.utime, ch, m.encode()) for i, (ch, m) in enumerate(msgs))


TYPE_INDEX = {"primary_cut_t": 0, "vezin_phase_t": 1, "vezin_cut_t": 2, "increment_result_t": 3,
              "cycle_summary_t": 4, "station_state_t": 5, "pile_profile_t": 6, "alarm_t": 7,
              "twin_status_t": 8}


def main():
    msgs = messages()
    # lcm_decoders: [type byte][message without its fingerprint].
    for channel, m in msgs:
        name = type(m).__name__
        write(CORPUS, "lcm_decoders", name, bytes([TYPE_INDEX[name]]) + m.encode()[8:])
    alarm = [m for _, m in msgs if type(m).__name__ == "alarm_t"][0].encode()
    # issue 17 item 3: string length INT32_MIN (alarm_t.rule at byte 24 after the hash).
    write(REGRESSIONS, "lcm_decoders", "issue17_3_alarm_string_int32_min",
          bytes([7]) + alarm[8:24] + b"\x80\x00\x00\x00" + alarm[28:])
    phase = [m for _, m in msgs if type(m).__name__ == "vezin_phase_t"][0].encode()
    write(REGRESSIONS, "lcm_decoders", "issue17_3_vezin_phase_string_int32_min",
          bytes([1]) + phase[8:29] + b"\x80\x00\x00\x00" + phase[33:])
    cut = msgs[0][1].encode()
    write(REGRESSIONS, "lcm_decoders", "issue17_3_negative_class_count",
          bytes([0]) + cut[8:24 + 4 + 1 + 48 + 2] + b"\x80" + cut[24 + 4 + 1 + 48 + 3:])

    # lcm_log_reader: a whole small recording, and its damaged variants.
    log = log_of(msgs)
    write(CORPUS, "lcm_log_reader", "one_cycle", log)
    write(CORPUS, "lcm_log_reader", "foreign", record(0, 0, "POSE", b"\x01\x02"))
    write(REGRESSIONS, "lcm_log_reader", "issue17_2_45_byte_log",
          struct.pack(">Iqqii", MAGIC, 0, 0, 16, 0x7FFFFFFF) + b"SAMPLELINE_CYCLEx")
    write(REGRESSIONS, "lcm_log_reader", "issue15_empty", b"")
    write(REGRESSIONS, "lcm_log_reader", "issue15_text", b"cycle,increments\n1,8\n")
    write(REGRESSIONS, "lcm_log_reader", "issue15_truncated", log[: len(log) // 2])
    for name, cycle in (("issue17_4_cycle_50000000", 50000000), ("issue17_4_negative_cycle", -3)):
        m = messages()
        m[0][1].cycle = cycle
        write(REGRESSIONS, "lcm_log_reader", name, log_of(m))

    # udpm_parser: datagrams framed [sender][length: 2 bytes][bytes].
    def frame(sender, datagram):
        return bytes([sender]) + struct.pack(">H", len(datagram)) + datagram

    short = struct.pack(">II", 0x4C433032, 1) + b"SAMPLELINE_STATUS\0" + msgs[-1][1].encode()
    write(CORPUS, "udpm_parser", "short_message", frame(0, short))
    body = bytes(range(256)) * 8
    parts = [body[0:1000], body[1000:2000], body[2000:]]
    fragments = b""
    for i, part in enumerate(parts):
        head = struct.pack(">IIIIHH", 0x4C433033, 9, len(body), 1000 * i, i, 3)
        fragments += frame(1, head + (b"BIG\0" if i == 0 else b"") + part)
    write(CORPUS, "udpm_parser", "three_fragments", fragments)
    write(REGRESSIONS, "udpm_parser", "issue17_1_two_datagrams",
          frame(2, struct.pack(">IIIIHH", 0x4C433033, 7, 1000, 0, 0, 2) + b"SAMPLELINE_CYCLE\0" + b"A" * 100)
          + frame(2, struct.pack(">IIIIHH", 0x4C433033, 7, 1000, 0xFFFFFFF0, 1, 2) + b"A" * 100))


if __name__ == "__main__":
    main()
