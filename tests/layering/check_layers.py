#!/usr/bin/env python3
"""The layering rule (docs/architecture.md): every #include points down.

Reads the allowed folder dependencies from layers.txt beside this file and checks every
.h and .cc under the listed folders of the source tree:
  - an #include "path" names a file of the tree whose folder the including folder may
    include (its own folder, or one listed for it);
  - an #include <name> does not start with a prefix forbidden for the folder (by its own
    `!` line or the nearest one above it in the tree), and where the folder has an `=`
    line, is a standard header or starts with one of its prefixes;
  - every folder that holds sources is listed (a new folder states its layer);
  - no include circle among a folder's units (a unit is a stem's .h and .cc: a.h includes
    b.h while b.cc includes a.h is a circle, as is a -> b -> c -> a): the declarations
    both sides need belong in a header of their own;
  - CLI11 is linked (CMake: CLI11::CLI11) only in twin/ and tests/.
Exit 0 and one line when the tree keeps the rule; 1 with one line per breach (file, line,
the include, what the folder may include) otherwise.

  check_layers.py [--root DIR] [--self-test]
--self-test plants an upward include, a CLI11 include outside the command line and an
include circle between two units of a folder in a copy of a minimal tree and checks that
each is reported; it is a ctest test of its own.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
QUOTE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
ANGLE = re.compile(r'^\s*#\s*include\s*<([^>]+)>')
SKIP_DIRS = {"tests", "build", "web", "docs", "scripts", "python", ".git", "node_modules"}


def read_layers(path):
    allowed, forbidden, only = {}, {}, {}
    for number, raw in enumerate(open(path), 1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        if ":" not in line:
            sys.exit(f"{path}:{number}: expected 'FOLDER: FOLDERS', got {raw.strip()!r}")
        folder, rest = line.split(":", 1)
        folder = folder.strip()
        names = rest.split()
        if folder.startswith("!"):
            forbidden[folder[1:]] = names
        elif folder.startswith("="):
            only[folder[1:]] = names
        else:
            if folder in allowed:
                sys.exit(f"{path}:{number}: folder {folder} listed twice")
            allowed[folder] = set(names)
    for folder, deps in allowed.items():
        for dep in deps:
            if dep not in allowed:
                sys.exit(f"{path}: {folder} may include {dep}, which is not a listed folder")
    return allowed, forbidden, only


def standard_header(name):
    """<vector>, <cmath>: the C++ standard library's headers have no '/' and no suffix."""
    return "/" not in name and "." not in name


def sources(root):
    """The tree's .h and .cc files: git's tracked files in a checkout (build trees of any
    name, generated sources, are not the tree's), else every file below the root."""
    if os.path.isdir(os.path.join(root, ".git")) or os.path.isfile(os.path.join(root, ".git")):
        listed = subprocess.run(["git", "-C", root, "ls-files", "*.h", "*.cc"],
                                capture_output=True, text=True, check=True).stdout.split()
        for path in sorted(listed):
            if path.split("/", 1)[0] not in SKIP_DIRS:
                yield os.path.normpath(path)
        return
    for top, dirs, files in os.walk(root):
        rel_top = os.path.relpath(top, root)
        if rel_top == ".":
            dirs[:] = [d for d in dirs if d not in SKIP_DIRS and not d.startswith("build")]
        for name in sorted(files):
            if name.endswith((".h", ".cc")):
                yield os.path.normpath(os.path.join(rel_top, name))


def forbidden_for(folder, forbidden):
    """The nearest rule up the tree: `!twin` covers twin/analysis, and `!twin/cli:` (empty)
    lifts it for the command line."""
    probe = folder
    while probe:
        if probe in forbidden:
            return forbidden[probe]
        probe = os.path.dirname(probe)
    return []


def unit_circles(includes):
    """The include circles among units. `includes` maps (folder, stem) to a list of
    (path, line, included path) for the quoted includes of another unit of the same folder.
    One line per circle (a strongly connected set of units), with the includes that close it.
    """
    graph = {u: {(os.path.dirname(t), os.path.splitext(os.path.basename(t))[0])
                 for _, _, t in edges} for u, edges in includes.items()}
    for targets in list(graph.values()):
        for t in targets:
            graph.setdefault(t, set())
    index, low, stack, on_stack, circles = {}, {}, [], set(), []

    def visit(unit):  # Tarjan's strongly connected components
        index[unit] = low[unit] = len(index)
        stack.append(unit)
        on_stack.add(unit)
        for nxt in sorted(graph[unit]):
            if nxt not in index:
                visit(nxt)
                low[unit] = min(low[unit], low[nxt])
            elif nxt in on_stack:
                low[unit] = min(low[unit], index[nxt])
        if low[unit] == index[unit]:
            members = set()
            while True:
                top = stack.pop()
                on_stack.discard(top)
                members.add(top)
                if top == unit:
                    break
            if len(members) > 1:
                circles.append(members)

    for unit in sorted(graph):
        if unit not in index:
            visit(unit)
    out = []
    for members in circles:
        folder = next(iter(members))[0]
        names = ", ".join(sorted(stem for _, stem in members))
        closing = [f"{path}:{line} includes {target}"
                   for unit in sorted(members) for path, line, target in includes.get(unit, [])
                   if (os.path.dirname(target),
                       os.path.splitext(os.path.basename(target))[0]) in members]
        out.append(f"{folder or '.'}: include circle among the units {names} ("
                   + "; ".join(closing) + "): move what both sides need into a header of "
                   "its own")
    return sorted(out)


def check(root, layers_path):
    allowed, forbidden, only = read_layers(layers_path)
    breaches = []
    checked = 0
    same_folder = {}  # (folder, stem) -> includes of another unit of the folder
    for path in sources(root):
        folder = os.path.dirname(path)
        if folder not in allowed:
            breaches.append(f"{path}: folder {folder or '.'} is not in {layers_path}: "
                            "state its layer there")
            continue
        checked += 1
        bad_prefixes = forbidden_for(folder, forbidden)
        with open(os.path.join(root, path), errors="replace") as f:
            for number, line in enumerate(f, 1):
                m = QUOTE.match(line)
                if m:
                    target = m.group(1)
                    if not os.path.isfile(os.path.join(root, target)):
                        continue  # generated (lcm-gen) or a system header in quotes
                    dep = os.path.dirname(target)
                    unit = (folder, os.path.splitext(os.path.basename(path))[0])
                    if dep == folder and os.path.splitext(os.path.basename(target))[0] != unit[1]:
                        same_folder.setdefault(unit, []).append((path, number, target))
                    if dep != folder and dep not in allowed[folder]:
                        may = " ".join(sorted(allowed[folder])) or "nothing"
                        breaches.append(f"{path}:{number}: includes \"{target}\": {folder} "
                                        f"may include only {may}")
                    continue
                m = ANGLE.match(line)
                if m:
                    name = m.group(1)
                    if folder in only and not standard_header(name) and not any(
                            name.startswith(p) for p in only[folder]):
                        breaches.append(f"{path}:{number}: includes <{name}>: {folder} may "
                                        "include only the standard library and "
                                        + " ".join(only[folder]) + " (layers.txt)")
                    for prefix in bad_prefixes:
                        if name.startswith(prefix):
                            breaches.append(f"{path}:{number}: includes <{name}>, forbidden "
                                            f"in {folder} (layers.txt)")
    breaches += unit_circles(same_folder)
    for top, dirs, files in os.walk(root):
        rel_top = os.path.relpath(top, root)
        if rel_top == ".":
            dirs[:] = [d for d in dirs if d not in {"build", ".git", "node_modules", "web"}
                       and not d.startswith("build")]
        if "CMakeLists.txt" not in files:
            continue
        rel = os.path.normpath(os.path.join(rel_top, "CMakeLists.txt"))
        if rel.startswith(("twin/", "tests/")):
            continue
        with open(os.path.join(top, "CMakeLists.txt")) as f:
            for number, line in enumerate(f, 1):
                if "CLI11::CLI11" in line.split("#", 1)[0]:
                    breaches.append(f"{rel}:{number}: links CLI11 outside the command line "
                                    "(twin/cli)")
    return checked, breaches


def self_test():
    """A minimal tree that keeps the rule, then one upward include, one CLI11 include and
    one include circle between two units of a folder."""
    tmp = tempfile.mkdtemp(prefix="layering_")
    try:
        os.makedirs(os.path.join(tmp, "low"))
        os.makedirs(os.path.join(tmp, "high"))
        layers = os.path.join(tmp, "layers.txt")
        with open(layers, "w") as f:
            f.write("low:\nhigh: low\n!low: CLI/\n=low: sundials/\n")
        with open(os.path.join(tmp, "low", "a.h"), "w") as f:
            f.write("#pragma once\n#include <vector>\n")
        with open(os.path.join(tmp, "high", "b.h"), "w") as f:
            f.write('#pragma once\n#include "low/a.h"\n')
        # Units of one folder that include each other one way only: no circle. A unit's
        # .cc including its own .h is none either.
        with open(os.path.join(tmp, "low", "c.h"), "w") as f:
            f.write('#pragma once\n#include "low/a.h"\n')
        with open(os.path.join(tmp, "low", "c.cc"), "w") as f:
            f.write('#include "low/c.h"\n')
        _, clean = check(tmp, layers)
        if clean:
            print("layering self-test: a clean tree reported", clean)
            return 1
        with open(os.path.join(tmp, "low", "a.h"), "a") as f:
            f.write('#include "high/b.h"\n#include <CLI/CLI.hpp>\n#include <yaml-cpp/yaml.h>\n')
        # c.h includes a.h; a.cc including c.h closes a circle of the units a and c.
        with open(os.path.join(tmp, "low", "a.cc"), "w") as f:
            f.write('#include "low/a.h"\n#include "low/c.h"\n')
        _, planted = check(tmp, layers)
        upward = [b for b in planted if 'includes "high/b.h"' in b]
        cli = [b for b in planted if "<CLI/CLI.hpp>" in b and "forbidden" in b]
        yaml = [b for b in planted if "<yaml-cpp/yaml.h>" in b]
        circle = [b for b in planted if "include circle among the units a, c" in b
                  and "low/a.cc:2 includes low/c.h" in b and "low/c.h:2 includes low/a.h" in b]
        if len(upward) != 1 or len(cli) != 1 or len(yaml) != 1 or len(circle) != 1:
            print("layering self-test: the planted breaches were not each reported once:",
                  planted)
            return 1
        print("layering self-test: pass (" + "; ".join(planted) + ")")
        return 0
    finally:
        shutil.rmtree(tmp)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--root", default=os.path.normpath(os.path.join(HERE, "..", "..")))
    parser.add_argument("--layers", default=os.path.join(HERE, "layers.txt"))
    parser.add_argument("--self-test", action="store_true")
    args = parser.parse_args()
    if args.self_test:
        return self_test()
    checked, breaches = check(args.root, args.layers)
    for b in breaches:
        print(b)
    if breaches:
        print(f"layering: {len(breaches)} breach(es) in {checked} files")
        return 1
    print(f"layering: pass ({checked} files, every include points down, no include circle "
          "within a folder)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
