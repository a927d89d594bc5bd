#!/usr/bin/env bash
# The renovation's results baseline (issue 26): twelve runs whose results.json and
# increments.csv must not change when code only moves. Both presets x both pass models x
# seeds 1 and 2, three replicates each, plus a five-cycle run of each preset and model.
# results.json is written without its wall times and version (they differ run to run), so
# two baselines compare with `diff -r` (the logs' paths are written relative to OUT_DIR).
#
#   scripts/results_baseline.sh BUILD_DIR OUT_DIR
set -euo pipefail
build=$(realpath "${1:?usage: results_baseline.sh BUILD_DIR OUT_DIR}")
out=$(realpath -m "${2:?usage: results_baseline.sh BUILD_DIR OUT_DIR}")
top=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$out"
mkdir -p "$out"
run() {  # NAME PRESET ARGS...
  local name=$1 preset=$2
  shift 2
  local dir="$out/raw/$name"
  # Exit 1 is a verdict (a failed check), not an error: the files are what is compared.
  (cd "$top" && "$build/sampleline" run "scenarios/$preset.yaml" --out "$dir" "$@" >"$out/$name.txt" 2>&1) ||
    [[ $? == 1 ]]
  python3 - "$dir/$preset/results.json" "$out/$name.results.json" "$out" <<'PY'
import json, sys
# Wall times and the version differ run to run; the log's path names the output folder.
def strip(node):
    if isinstance(node, dict):
        return {k: strip(v) for k, v in node.items() if k not in ("wall_s", "version", "wall_seconds")}
    if isinstance(node, list):
        return [strip(v) for v in node]
    if isinstance(node, str):
        return node.replace(sys.argv[3], "OUT")
    return node
with open(sys.argv[1]) as f:
    doc = json.load(f)
with open(sys.argv[2], "w") as f:
    json.dump(strip(doc), f, indent=1, sort_keys=True)
PY
  cp "$dir/$preset/increments.csv" "$out/$name.increments.csv"
}
for preset in cds_original cds_improved; do
  for model in dem geometric; do
    for seed in 1 2; do
      run "${preset}_${model}_seed${seed}" "$preset" --pass-model "$model" --seed "$seed" --replicates 3
    done
    run "${preset}_${model}_cycles5" "$preset" --pass-model "$model" --cycles 5 --replicates 1
  done
done
rm -rf "$out/raw"
# The terminal output carries wall times too; keep only the results files.
rm -f "$out"/*.txt
echo "results_baseline: $(ls "$out" | wc -l) files in $out"
