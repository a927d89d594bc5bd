#!/usr/bin/env python3
"""Compares two results.json field by field and names every difference.

    scripts/compare_results.py BEFORE.json AFTER.json [--ignore KEY ...]

Wall times (`wall_s`), the program `version` and the LCM log's path (`lcm_log`) are
ignored by default: they differ between any two runs. Numbers must be equal exactly;
each difference is printed with its path, both values and, for numbers, the absolute
difference. Fields present on one side only are named. Lists of entries with a "key" (the
scenario's parameters) are compared by key. Exit 0 when nothing differs,
1 otherwise.
"""

import argparse
import json
import sys

DEFAULT_IGNORED = {"wall_s", "version", "lcm_log"}


def keyed(v):
    return isinstance(v, list) and v and all(isinstance(e, dict) and "key" in e for e in v)


def walk(a, b, path, ignored, out):
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if k in ignored:
                continue
            p = f"{path}.{k}" if path else k
            if k not in a:
                out.append((p, "only after", None, b[k]))
            elif k not in b:
                out.append((p, "only before", a[k], None))
            else:
                walk(a[k], b[k], p, ignored, out)
    elif keyed(a) and keyed(b):
        # A list of named entries (the parameters): compared by name, not by position.
        walk({e["key"]: e for e in a}, {e["key"]: e for e in b}, path, ignored, out)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            out.append((path, f"length {len(a)} -> {len(b)}", None, None))
        for i, (x, y) in enumerate(zip(a, b)):
            walk(x, y, f"{path}[{i}]", ignored, out)
    elif a != b:
        out.append((path, "value", a, b))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("before")
    ap.add_argument("after")
    ap.add_argument("--ignore", action="append", default=[], help="a key to ignore anywhere")
    ap.add_argument("--max", type=int, default=40, help="differences printed (all are counted)")
    args = ap.parse_args()
    with open(args.before) as f:
        a = json.load(f)
    with open(args.after) as f:
        b = json.load(f)
    diffs = []
    walk(a, b, "", DEFAULT_IGNORED | set(args.ignore), diffs)
    for p, kind, x, y in diffs[: args.max]:
        if kind == "value" and isinstance(x, (int, float)) and isinstance(y, (int, float)):
            print(f"  {p}: {x!r} -> {y!r} (diff {abs(x - y):.3g})")
        elif kind == "value":
            print(f"  {p}: {json.dumps(x)[:120]} -> {json.dumps(y)[:120]}")
        else:
            shown = json.dumps(x if y is None else y)[:120]
            print(f"  {p}: {kind} {shown}")
    if len(diffs) > args.max:
        print(f"  ... and {len(diffs) - args.max} more")
    print(f"{len(diffs)} difference(s): {args.before} vs {args.after}")
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main())
