#!/usr/bin/env python3
"""ctest: the Python log reader (sampleline_log.py) on hostile logs (issue 33 finding 6).

Channel names become file names inside --out and nowhere else, one file per channel; a
resync costs bytes read linear in the log; every failure is an exit status with the C++
commands' meaning (0 whole, 1 incomplete or not all written, 2 not a recording or bad
input, 3 internal error) and a message, never a traceback. The logs are crafted here
(crafted_logs.py).

Environment: PYTHONPATH holds build/python (the generated types).
"""

import csv
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
from unittest import mock

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import crafted_logs  # noqa: E402
import sampleline_log  # noqa: E402
from crafted_logs import message, record  # noqa: E402

READER = os.path.join(HERE, "sampleline_log.py")
STATUS = record("SAMPLELINE_STATUS", message("status"), 9, 9)  # the twin's end of run


class CountingFile:
    """A file whose reads are counted into `counter` (a one-item list)."""

    def __init__(self, f, counter):
        self._f, self._counter = f, counter

    def read(self, *args):
        data = self._f.read(*args)
        self._counter[0] += len(data)
        return data

    def __getattr__(self, name):
        return getattr(self._f, name)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self._f.close()

    def __iter__(self):
        return iter(self._f)


class HostileLogTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="hostile_logs_test_")
        self.out = os.path.join(self.dir, "out")

    def tearDown(self):
        shutil.rmtree(self.dir)

    def log(self, data, name="log.lcmlog"):
        path = os.path.join(self.dir, name)
        with open(path, "wb") as f:
            f.write(data)
        return path

    def run_reader(self, *args):
        """The program as a user runs it: (exit status, stderr)."""
        done = subprocess.run([sys.executable, READER, *args], capture_output=True, text=True)
        self.assertNotIn("Traceback", done.stderr)
        return done.returncode, done.stderr

    def tables(self):
        """file name -> data rows of each CSV in --out."""
        out = {}
        for name in os.listdir(self.out):
            with open(os.path.join(self.out, name), newline="", encoding="utf-8") as f:
                out[name] = list(csv.reader(f))[1:]
        return out

    def test_channel_names_become_files_inside_out_one_each(self):
        channels = [b"SAMPLELINE_STATE_/../../escaped", b"SAMPLELINE_STATE_\x00nul",
                    b"SAMPLELINE_STATE_\xff", b"SAMPLELINE_STATE_\xfe",  # one U+FFFD if decoded
                    b"SAMPLELINE_STATE_x", b"SAMPLELINE_STATE_X",        # one name, ignoring case
                    b"SAMPLELINE_STATE_a%2Fb", b"SAMPLELINE_STATE_a/b",  # '%' itself escaped
                    b"SAMPLELINE_STATE_.", b"SAMPLELINE_STATE_" + b"s" * 238]  # 255 bytes
        path = self.log(b"".join(record(c, message("station")) for c in channels) + STATUS)
        status, err = self.run_reader(path, "--out", self.out)
        self.assertEqual(status, 0, err)
        self.assertEqual(sorted(os.listdir(self.dir)), ["log.lcmlog", "out"])
        tables = self.tables()
        # One file per channel (the 10 above and the status), one row in each.
        self.assertEqual(len(tables), len(channels) + 1)
        self.assertTrue(all(len(rows) == 1 for rows in tables.values()), tables)
        # '/' and '.' are written %2F and %2E: one path component, never "..".
        self.assertIn("SAMPLELINE_STATE_%2F%2E%2E%2F%2E%2E%2Fescaped.csv", tables)
        self.assertIn("SAMPLELINE_STATE_%00nul.csv", tables)

    def test_an_absolute_channel_with_an_empty_prefix_stays_inside_out(self):
        target = os.path.join(self.dir, "outside")
        path = self.log(record(target, message("cycle")) + STATUS)
        status, err = self.run_reader(path, "--out", self.out, "--prefix", "")
        self.assertEqual(status, 0, err)
        self.assertFalse(os.path.exists(target + ".csv"))
        self.assertEqual(len(self.tables()), 2)  # the absolute channel's and the status

    def test_a_symbolic_link_in_out_is_not_followed(self):
        victim = os.path.join(self.dir, "victim")
        with open(victim, "w") as f:
            f.write("keep\n")
        os.makedirs(self.out)
        os.symlink(victim, os.path.join(self.out, "SAMPLELINE_CYCLE.csv"))
        path = self.log(crafted_logs.CRAFTED["clean"])
        status, err = self.run_reader(path, "--out", self.out)
        self.assertEqual(status, 1, err)  # the CSVs are not all written
        self.assertIn("writing the CSVs", err)
        with open(victim) as f:
            self.assertEqual(f.read(), "keep\n")

    def test_exit_status_says_what_the_log_is(self):
        expected = {  # each as the C++ commands say it (twin/cli/command_support.h)
            "clean": 0, "empty": 2, "text": 2, "other_channels_only": 2,
            "cut_in_body": 1, "garbage_first": 2,  # no sync word first: not an LCM log
            "trailing_short_garbage": 1, "message_trailing_byte": 1, "channel_256_bytes": 1,
            "data_length_2g": 1,  # cut short, with a channel under the prefix
        }
        for name, status in expected.items():
            with self.subTest(log=name):
                got, err = self.run_reader(self.log(crafted_logs.CRAFTED[name], name))
                self.assertEqual(got, status, err)
        self.assertEqual(self.run_reader(self.dir)[0], 2)  # a folder
        self.assertEqual(self.run_reader(os.path.join(self.dir, "missing"))[0], 2)
        self.assertEqual(self.run_reader()[0], 2)  # no argument

    def test_a_status_without_the_end_is_incomplete(self):
        running = sampleline_log.sampleline_lcm.twin_status_t()
        path = self.log(record("SAMPLELINE_STATUS", running.encode()))
        self.assertEqual(self.run_reader(path)[0], 1)

    def test_an_internal_error_exits_3_without_a_traceback(self):
        path = self.log(crafted_logs.CRAFTED["clean"])
        with mock.patch.object(sampleline_log, "decode", side_effect=KeyError("planted")):
            with mock.patch("sys.stderr") as stderr:
                self.assertEqual(sampleline_log.main([path]), 3)
        said = "".join(call.args[0] for call in stderr.write.call_args_list)
        self.assertIn("internal error: KeyError", said)

    def test_channels_past_the_cap_are_counted_not_written(self):
        # 3 channels allowed, 2 files open at once: the 4th channel and the status are
        # refused, the first channel's file is reopened to append its second row.
        names = [b"SAMPLELINE_STATE_%d" % i for i in range(4)] + [b"SAMPLELINE_STATE_0"]
        path = self.log(b"".join(record(n, message("station")) for n in names) + STATUS)
        with mock.patch.object(sampleline_log.channel_files, "MAX_CHANNEL_FILES", 3), \
                mock.patch.object(sampleline_log.channel_files, "MAX_OPEN_FILES", 2), \
                mock.patch.object(sampleline_log, "MAX_COUNTED_CHANNELS", 3), \
                mock.patch("sys.stdout"), mock.patch("sys.stderr"):
            self.assertEqual(sampleline_log.main([path, "--out", self.out]), 1)
            log = sampleline_log.convert(path, "SAMPLELINE_", self.out)
        rows = {name: len(r) for name, r in self.tables().items()}
        self.assertEqual(rows, {"SAMPLELINE_STATE_0.csv": 2, "SAMPLELINE_STATE_1.csv": 1,
                                "SAMPLELINE_STATE_2.csv": 1})
        # Counted by name: the first 3 channels; the 4th and the status only as a number.
        self.assertEqual(sorted(log.counts), ["SAMPLELINE_STATE_0", "SAMPLELINE_STATE_1",
                                              "SAMPLELINE_STATE_2"])
        self.assertEqual((log.uncounted, log.refused_rows), (2, 2))

    def bytes_read(self, records):
        path = self.log(crafted_logs.clean_log(records, b"\x00"), "g%d" % records)
        counter = [0]
        real_open = open

        def counting_open(*args, **kwargs):
            return CountingFile(real_open(*args, **kwargs), counter)

        with mock.patch("builtins.open", counting_open):
            log = sampleline_log.read_log(path)
        self.assertEqual(len(log.rows["SAMPLELINE_CYCLE"]), records)
        return counter[0], os.path.getsize(path)

    def test_resync_reads_each_byte_once(self):
        # One garbage byte before each record: the reader read the rest of the file at each
        # (issue 33: 80 000 records in 29 s), so twice the records read four times the
        # bytes. A linear reader reads the file once (plus a record per 64 KiB window).
        small, small_size = self.bytes_read(1000)
        large, large_size = self.bytes_read(2000)
        self.assertLessEqual(large, 1.01 * large_size)
        self.assertLess(large / small, 2.2)  # 2.0 linear, 4.0 quadratic
        self.assertGreater(small, small_size - 1)  # every byte was read (the count is real)


if __name__ == "__main__":
    unittest.main()
