#!/usr/bin/env python3
"""ctest: the Python framing of LCM logs (lcm_eventlog.py) against the C++ reader's.

Each crafted log (crafted_logs.py, built here) is read by both: every record each accepts
(offset, event number, timestamp, channel, data) and the damage each counts must be the
same, and so must what decodes on the catalogue's channels. The resync is linear: bytes
read from the disk, a deterministic count, double when the log doubles.

Environment: PYTHONPATH holds build/python (the generated types), SAMPLELINE_LOG_RECORDS is
build/tests/messaging/messaging_log_records (tests/messaging/log_records_tool.cc).
"""

import os
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import crafted_logs  # noqa: E402
import lcm_eventlog  # noqa: E402
import sampleline_log  # noqa: E402


def python_view(path):
    """The records and damage as lcm_eventlog.py and sampleline_log.decode see them."""
    with lcm_eventlog.EventLogReader(path) as reader:
        records = list(reader.records())
        d = reader.damage
        damage = (d.skipped_bytes, d.bad_headers, d.oversize_records, d.truncated)
    return records, damage


def cpp_view(path):
    """The same from messaging_log_records: (records, statuses, damage)."""
    out = subprocess.run([os.environ["SAMPLELINE_LOG_RECORDS"], path], check=True,
                         capture_output=True, text=True).stdout.splitlines()
    records, statuses = [], []
    for line in out[:-1]:
        _, index, offset, event, stamp, channel, data, status = line.split(" ")
        unhex = (lambda h: b"" if h == "-" else bytes.fromhex(h))
        records.append(lcm_eventlog.Record(int(index), int(offset), int(event), int(stamp),
                                           unhex(channel), unhex(data)))
        statuses.append(status)
    word, skipped, bad, oversize, truncated = out[-1].split(" ")
    assert word == "damage", out[-1]
    return records, statuses, (int(skipped), int(bad), int(oversize), truncated == "1")


def decodes(data):
    try:
        sampleline_log.decode(data)
        return True
    except ValueError:
        return False


class AgreementTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="lcm_eventlog_test_")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir)

    def write(self, name, data):
        path = os.path.join(self.dir, name + ".lcmlog")
        with open(path, "wb") as f:
            f.write(data)
        return path

    def test_both_readers_accept_the_same_records_of_every_crafted_log(self):
        for name, data in crafted_logs.CRAFTED.items():
            with self.subTest(log=name):
                path = self.write(name, data)
                records, damage = python_view(path)
                cpp_records, statuses, cpp_damage = cpp_view(path)
                self.assertEqual(records, cpp_records)
                self.assertEqual(damage, cpp_damage)
                for record, status in zip(records, statuses):
                    if status in ("decoded", "unreadable"):  # a catalogue channel
                        self.assertEqual(decodes(record.data), status == "decoded",
                                         "record %d" % record.index)

    def test_the_crafted_logs_cover_each_rule(self):
        # Each rule of the framing is met by some crafted log, in each reader: a test
        # that compared only clean logs could not fail.
        seen = [python_view(self.write(n, d))[1] for n, d in crafted_logs.CRAFTED.items()]
        self.assertTrue(any(s[0] > 0 for s in seen))  # garbage skipped
        self.assertTrue(any(s[1] > 0 for s in seen))  # bad headers
        self.assertTrue(any(s[2] > 0 for s in seen))  # over a cap
        self.assertTrue(any(s[3] for s in seen))      # cut short

    def test_one_garbage_byte_per_record(self):
        # 20 records after one zero byte each, and the status: 21 bytes skipped, 21 records.
        records, damage = python_view(self.write("g", crafted_logs.CRAFTED["garbage_before_each"]))
        self.assertEqual(len(records), 21)
        self.assertEqual(damage, (21, 0, 0, False))


class LinearResyncTest(unittest.TestCase):
    def bytes_read(self, records):
        with tempfile.NamedTemporaryFile(suffix=".lcmlog") as f:
            f.write(crafted_logs.clean_log(records, b"\x00"))
            f.flush()
            size = os.path.getsize(f.name)
            with lcm_eventlog.EventLogReader(f.name) as reader:
                count = sum(1 for _ in reader.records())
                self.assertEqual(count, records + 1)
                return reader.bytes_read, size

    def test_bytes_read_grow_with_the_file_not_its_square(self):
        # One garbage byte before each record made the reader read the rest of the file at
        # each of them (issue 33 finding 6: 80 000 records, 29 s): doubling the log read
        # four times the bytes. Now each byte is read once, plus at most one record per
        # window move (WINDOW_BYTES, 64 KiB, against ~230-byte records).
        small, small_size = self.bytes_read(2000)
        large, large_size = self.bytes_read(4000)
        self.assertLessEqual(small, 1.01 * small_size)
        self.assertLessEqual(large, 1.01 * large_size)
        self.assertLess(large / small, 2.2)  # 2 for a linear reader, 4 for the old one

    def test_a_sync_flood_is_read_once(self):
        # 2000 sync words in a row: each is a bad header (its lengths are the next sync
        # word's bytes, negative), skipped by 1 byte to the next.
        data = crafted_logs.CRAFTED["sync_flood"]
        with tempfile.NamedTemporaryFile(suffix=".lcmlog") as f:
            f.write(data)
            f.flush()
            with lcm_eventlog.EventLogReader(f.name) as reader:
                self.assertEqual(len(list(reader.records())), 2)
                self.assertLessEqual(reader.bytes_read, len(data))


if __name__ == "__main__":
    unittest.main()
