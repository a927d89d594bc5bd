#!/usr/bin/env python3
"""The active zone against the full simulation (docs/segregation.md, "Shortcuts and their
checks"): two sets of belt-transfer runs of one plant, same seeds, read from the discharge
CSVs `sampleline calibrate segregation-experiment` writes (several seeds per file allowed),
and optionally their runs.csv files (splash, spill, cost).

    segregation_zone_check.py --full A.csv [A2.csv ...] --zone B.csv [B2.csv ...]
        [--full-runs R.csv ...] [--zone-runs R.csv ...]

Prints, per seed, the 5/50/95 % mass times of both; the per-bin, per-class mass difference
between the two runs of a seed (rms over bins, classes and seeds) beside the difference
between two seeds of the full simulation (rms over bins, classes and pairs of seeds): the
seed-to-seed spread the shortcut is measured against; the difference of the two mean curves
beside what the seed-to-seed spread alone gives it (sd sqrt(2 / n)); and from runs.csv the
splashed and spilled counts, particle-steps and CPU seconds.
"""
import argparse
import csv
import itertools
import math
from collections import defaultdict


def read_discharge(paths):
    """{seed: {(bin_start, class): kg}}"""
    runs = defaultdict(dict)
    for path in paths:
        with open(path) as f:
            for r in csv.DictReader(f):
                key = (round(float(r["bin_start_s"]), 9), int(r["class"]))
                runs[int(r["seed"])][key] = runs[int(r["seed"])].get(key, 0.0) + float(r["mass_kg"])
    return runs


def read_runs(paths):
    out = {}
    for path in paths:
        with open(path) as f:
            for r in csv.DictReader(f):
                out[int(r["seed"])] = r
    return out


def mass_times(run, bin_s, shares=(0.05, 0.5, 0.95)):
    bins = sorted({b for b, _ in run})
    per_bin = [sum(m for (b, _), m in run.items() if b == x) for x in bins]
    total = sum(per_bin)
    out, acc, i = [], 0.0, 0
    for share in shares:
        while i < len(per_bin) and acc + per_bin[i] < share * total:
            acc += per_bin[i]
            i += 1
        out.append(bins[min(i, len(bins) - 1)] + bin_s)
    return out


def rms(values):
    values = list(values)
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--full", nargs="+", required=True)
    ap.add_argument("--zone", nargs="+", required=True)
    ap.add_argument("--full-runs", nargs="*", default=[])
    ap.add_argument("--zone-runs", nargs="*", default=[])
    ap.add_argument("--bin", type=float, default=0.25)
    a = ap.parse_args()
    full, zone = read_discharge(a.full), read_discharge(a.zone)
    seeds = sorted(set(full) & set(zone))
    if not seeds:
        raise SystemExit("no seed in both sets")
    keys = sorted({k for s in seeds for k in full[s]} | {k for s in seeds for k in zone[s]})
    g = lambda run, k: run.get(k, 0.0) * 1000.0  # g
    print("seeds", seeds)
    print("5/50/95 % mass times (s), full | zone:")
    for s in seeds:
        print("  seed %d: %s | %s" % (s, " ".join("%.3f" % t for t in mass_times(full[s], a.bin)),
                                      " ".join("%.3f" % t for t in mass_times(zone[s], a.bin))))
    same = rms(g(zone[s], k) - g(full[s], k) for s in seeds for k in keys)
    pairs = list(itertools.combinations(seeds, 2))
    between = rms(g(full[s], k) - g(full[t], k) for s, t in pairs for k in keys)
    between_zone = rms(g(zone[s], k) - g(zone[t], k) for s, t in pairs for k in keys)
    print("per-bin, per-class mass difference (g, rms over %d bin-class cells):" % len(keys))
    print("  zone - full, same seed:        %.3f" % same)
    print("  full seed - full other seed:   %.3f" % between)
    print("  zone seed - zone other seed:   %.3f" % between_zone)
    n = len(seeds)
    mean_diff = rms(sum(g(zone[s], k) - g(full[s], k) for s in seeds) / n for k in keys)
    sd = between / math.sqrt(2.0)
    print("  mean curves, zone - full:      %.3f (seed-to-seed spread alone: %.3f)"
          % (mean_diff, sd * math.sqrt(2.0 / n)))
    classes = sorted({c for _, c in keys})
    for c in classes:
        ft = [sum(m for (b, cc), m in full[s].items() if cc == c) * 1000 for s in seeds]
        zt = [sum(m for (b, cc), m in zone[s].items() if cc == c) * 1000 for s in seeds]
        fm = [sum((b + a.bin / 2) * m for (b, cc), m in full[s].items() if cc == c) /
              max(1e-300, sum(m for (b, cc), m in full[s].items() if cc == c)) for s in seeds]
        zm = [sum((b + a.bin / 2) * m for (b, cc), m in zone[s].items() if cc == c) /
              max(1e-300, sum(m for (b, cc), m in zone[s].items() if cc == c)) for s in seeds]
        print("  class %d: discharged g full %s | zone %s; mean time s full %s | zone %s" % (
            c, " ".join("%.2f" % x for x in ft), " ".join("%.2f" % x for x in zt),
            " ".join("%.2f" % x for x in fm), " ".join("%.2f" % x for x in zm)))
    fr, zr = read_runs(a.full_runs), read_runs(a.zone_runs)
    for s in seeds:
        if s in fr and s in zr:
            f, z = fr[s], zr[s]
            ps = lambda r: int(r["particle_steps"])
            print("  seed %d: splashed %s | %s; spilled %s | %s; particle-steps %.3g | %.3g "
                  "(ratio %.2f, carried %.3g); CPU s %.1f | %.1f (ratio %.2f)" % (
                      s, f["splashed_count"], z["splashed_count"], f["spilled_count"],
                      z["spilled_count"], ps(f), ps(z), ps(f) / ps(z),
                      float(z.get("carried_particle_steps", 0) or 0), float(f["cpu_s"]),
                      float(z["cpu_s"]), float(f["cpu_s"]) / float(z["cpu_s"])))


if __name__ == "__main__":
    main()
