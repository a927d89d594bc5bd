#!/usr/bin/env bash
# The DEM study of this line, run through the twin (issue #8), as one command:
#   ./scripts/study.sh [OUT] [REPLICATES]
# 1. the study's four sweeps (scenarios/study/all.yaml: 5 levels x 4 parameters x 3
#    replicates, particle stage), resumable: rerunning skips finished points;
# 2. the plant's two configurations with the particle stage (REPLICATES each, default 5);
# 3. the same before/after as one paired comparison (`sampleline compare`, common random
#    numbers: REPLICATES pairs);
# 4. docs/study.md and its plots (docs/img/study/) from those results.
# SAMPLELINE_STUDY_SWEEP=FILE runs another sweep file and SAMPLELINE_STUDY_DOC=FILE writes
# the page elsewhere (CI runs a small study into the build tree).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
out=${1:-results/study}
replicates=${2:-5}
sweep=${SAMPLELINE_STUDY_SWEEP:-scenarios/study/all.yaml}
doc=${SAMPLELINE_STUDY_DOC:-docs/study.md}
bin=${SAMPLELINE_BIN:-./build/sampleline}
[[ -x $bin ]] || { echo "study: build first (README quick start)" >&2; exit 2; }
start=$(date +%s.%N)
# SAMPLELINE_STUDY_PASS_MODEL=geometric swaps the particle stage for the geometric model
# everywhere (a quick check of the pipeline); the study itself uses the particle stage.
sweep_flag=()
model_flag=(--pass-model dem)
if [[ -n ${SAMPLELINE_STUDY_PASS_MODEL:-} ]]; then
  sweep_flag=(--pass-model "$SAMPLELINE_STUDY_PASS_MODEL")
  model_flag=(--pass-model "$SAMPLELINE_STUDY_PASS_MODEL")
fi
# A sweep, run or comparison whose checks fail exits 1: that is a result the page reports,
# not a failure of the study (2 is bad input, 3 a run that could not finish, 130 and 143 an
# interruption: those stop it).
verdict() {
  local status=0
  "$@" || status=$?
  ((status <= 1)) || { echo "study: $2 exited $status" >&2; exit "$status"; }
}
verdict "$bin" sweep "$sweep" --out "$out/sweeps" --jobs "$(nproc)" "${sweep_flag[@]}"
# --resume keeps a configuration's results only when they are of this very command (its
# fingerprint: replicates, pass model, every key); a folder of another refuses (exit 2).
for config in cds_original cds_improved; do
  verdict "$bin" run "scenarios/$config.yaml" --replicates "$replicates" "${model_flag[@]}" \
    --out "$out/configs" --resume > /dev/null
done
verdict "$bin" compare scenarios/cds_original.yaml scenarios/cds_improved.yaml \
  --replicates "$replicates" "${model_flag[@]}" --out "$out/compare" > "$out/compare.txt"
end=$(date +%s.%N)
node scripts/study_report.mjs "$out" "$sweep" "$doc" "$(awk "BEGIN{print $end - $start}")"
echo "study: $doc written from $out"
