#!/usr/bin/env python3
"""The convergence study's table (docs/calibration.md, between the convergence markers) from
its journal and logs (scripts/lab_convergence.sh): one row a run, in journal order.

    scripts/lab_convergence_table.py [DIR]    (DIR: docs/calibration/convergence)
    scripts/lab_convergence_table.py --write  (replaces the table in docs/calibration.md)
"""
import csv
import pathlib
import re
import sys

top = pathlib.Path(__file__).resolve().parent.parent
args = [a for a in sys.argv[1:] if a != "--write"]
study = pathlib.Path(args[0]) if args else top / "docs/calibration/convergence"


def table():
    lines = ["| run | test | seed | solver iterations | step (ms) | fill (mm) | out at 1 s | reading (deg) | at rest | CPU (s) |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    with open(study / "journal.csv", newline="") as f:
        for r in csv.DictReader(f):
            log = (study / "logs" / f"{r['id']}.txt").read_text()
            m = re.search(r"fill height ([0-9.]+) mm", log)
            fill = f"{float(m.group(1)):.1f}" if m else ""
            reading = f"{float(r['angle_deg']):.1f}" + ("*" if r["bounded"] == "yes" else "")
            if r["test"] == "draw_down" and r["left_deg"]:
                reading += f" (L {float(r['left_deg']):.1f}, R {float(r['right_deg']):.1f})"
            lines.append(f"| {r['id']} | {r['test'].replace('_', ' ')} | {r['seed']} | "
                         f"{r['solver_iterations']} | {float(r['time_step_s']) * 1e3:g} | {fill} | "
                         f"{r['flowed_out']} | {reading} | {r['at_rest']} | {float(r['cpu_s']):.0f} |")
    return "\n".join(lines) + "\n"


if "--write" in sys.argv:
    doc = top / "docs/calibration.md"
    text = doc.read_text()
    new, n = re.subn(r"(<!-- convergence:begin -->\n).*?(<!-- convergence:end -->)",
                     lambda m: m.group(1) + table() + m.group(2), text, flags=re.S)
    if n != 1:
        sys.exit(f"{doc}: no convergence markers")
    doc.write_text(new)
else:
    sys.stdout.write(table())
