#!/usr/bin/env python3
"""ctest: the Python log reader on a log the twin wrote (issue #15 item 7).

Environment: PYTHONPATH holds build/python (the generated types), SAMPLELINE_PROGRAM is
build/sampleline, SAMPLELINE_SOURCE_DIR the repository.
"""

import csv
import glob
import json
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sampleline_log  # noqa: E402


class PythonReaderTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="python_reader_test_")
        source = os.environ["SAMPLELINE_SOURCE_DIR"]
        # The original plant, 2 cycles, geometric pass model: a real twin log (0.4 s).
        # Exit 1 is a verdict, not an error: the plant's vezin fails the 0.6 m/s rule at the
        # stream's outer edge (0.635 m/s, issue 30); the log is what this test reads.
        run = subprocess.run([os.environ["SAMPLELINE_PROGRAM"], "run",
                              os.path.join(source, "scenarios", "cds_original.yaml"), "--cycles",
                              "2", "--replicates", "1", "--pass-model", "geometric", "--out",
                              cls.dir],
                             stdout=subprocess.DEVNULL,
                             env=dict(os.environ, LCM_DEFAULT_URL="memq://"))
        if run.returncode not in (0, 1):
            raise subprocess.CalledProcessError(run.returncode, run.args)
        cls.log_path = glob.glob(os.path.join(cls.dir, "*", "*.lcmlog"))[0]
        with open(glob.glob(os.path.join(cls.dir, "*", "results.json"))[0]) as f:
            cls.results = json.load(f)
        cls.log = sampleline_log.read_log(cls.log_path)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir)

    def test_every_message_is_read_and_numbered_without_gaps(self):
        rows = [r for channel in self.log.rows.values() for r in channel]
        self.assertEqual(self.log.unreadable, 0)
        self.assertFalse(self.log.truncated)
        # results.json counts what the publisher sent; the log holds each message once.
        self.assertEqual(len(rows), self.results["replicates"][0]["bus_messages"])
        # seq: the publisher's number, +1 per message on any channel, from 0.
        self.assertEqual(sorted(r["seq"] for r in rows), list(range(len(rows))))

    def test_cycles_and_increments_match_the_runs_results(self):
        cycles = self.results["replicates"][0]["cycles"]
        summaries = self.log.rows["SAMPLELINE_CYCLE"]
        increments = self.log.rows["SAMPLELINE_INCREMENT"]
        self.assertEqual(len(summaries), len(cycles))
        self.assertEqual(len(increments), sum(len(c["vezin_increments"]) for c in cycles))
        for summary in summaries:
            mine = [i for i in increments if i["cycle"] == summary["cycle"]]
            self.assertEqual(summary["increments"], len(mine))
            # The composite is the sum of the cycle's increments (mass conservation), per
            # class, to rounding of the sums.
            for k in range(summary["n_classes"]):
                total = sum(i["sample_kg"][k] for i in mine)
                self.assertAlmostEqual(summary["sample_kg"][k], total, delta=1e-12 * (1 + total))

    def test_csv_has_one_row_per_message(self):
        out = os.path.join(self.dir, "csv")
        self.assertEqual(sampleline_log.main([self.log_path, "--out", out]), 0)
        with open(os.path.join(out, "SAMPLELINE_VEZIN_CUT.csv")) as f:
            table = list(csv.DictReader(f))
        self.assertEqual(len(table), len(self.log.rows["SAMPLELINE_VEZIN_CUT"]))
        self.assertEqual(table[0]["type"], "vezin_cut_t")

    def test_damaged_logs_are_reported_not_fatal(self):
        with open(self.log_path, "rb") as f:
            clean = f.read()
        cut = os.path.join(self.dir, "cut.lcmlog")
        with open(cut, "wb") as f:
            f.write(clean[: len(clean) // 2])
        self.assertTrue(sampleline_log.read_log(cut).truncated)
        self.assertEqual(sampleline_log.main([cut]), 1)
        # issue 17's 45-byte record: a data length of 0x7fffffff.
        crafted = os.path.join(self.dir, "crafted.lcmlog")
        with open(crafted, "wb") as f:
            f.write(struct.pack(">Iqqii", 0xEDA1DA01, 0, 0, 16, 0x7FFFFFFF) + b"SAMPLELINE_CYCLEx")
        log = sampleline_log.read_log(crafted)
        self.assertTrue(log.truncated)
        self.assertEqual(log.rows, {})
        text = os.path.join(self.dir, "text.lcmlog")
        with open(text, "w") as f:
            f.write("not a log\n")
        self.assertEqual(sampleline_log.main([text]), 2)
        # A string length of INT32_MIN in a vezin phase: counted as unreadable.
        first = [i for i in range(len(clean)) if clean.startswith(b"SAMPLELINE_VEZIN_PHASE", i)][0]
        at = first + len("SAMPLELINE_VEZIN_PHASE") + 24 + 4 + 1
        bad = os.path.join(self.dir, "bad.lcmlog")
        with open(bad, "wb") as f:
            f.write(clean[:at] + b"\x80\x00\x00\x00" + clean[at + 4:])
        self.assertEqual(sampleline_log.read_log(bad).unreadable, 1)


if __name__ == "__main__":
    unittest.main()
