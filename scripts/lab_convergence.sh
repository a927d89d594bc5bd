#!/usr/bin/env bash
# The virtual lab's box tests in the solver's iterations and the time step (issue 31; the
# question of docs/calibration.md, "The bed does not come to rest, and the solver
# iterations"): each run of PLAN (one line: id, test, seed, iterations, time step in s,
# longest drain in s) is one `calibrate --box-flow-only` or `--draw-down-only` at the
# study's own contact values (rolling, friction and adhesion scales 1), and is journaled as
# it ends (a row of DIR/journal.csv and its whole output in DIR/logs/ID.txt), so that a
# stopped session resumes with the runs still missing.
#
#   scripts/lab_convergence.sh SAMPLELINE_BINARY DIR
# DIR holds plan.txt. Run it at nice; a copy of the binary keeps later builds from
# replacing it mid-run. Exit 0 when every planned run is in the journal.
set -euo pipefail
bin=$(realpath "${1:?usage: lab_convergence.sh SAMPLELINE_BINARY DIR}")
dir=${2:?usage: lab_convergence.sh SAMPLELINE_BINARY DIR}
top=$(cd "$(dirname "$0")/.." && pwd)
plan=$dir/plan.txt
journal=$dir/journal.csv
mkdir -p "$dir/logs"
[[ -f $journal ]] || echo "id,test,seed,solver_iterations,time_step_s,drain_max_s,commit,version,angle_deg,left_deg,right_deg,flowed_out,bounded,at_rest,cpu_s,wall_s,load,ended_utc" >"$journal"
commit=$(git -C "$top" rev-parse --short HEAD)
version=$("$bin" --version 2>/dev/null | head -n 1 || echo unknown)
scenario=$(mktemp --suffix=.yaml)
scratch=$(mktemp -d)  # --out: the single-test commands write nothing there
trap 'rm -rf "$scenario" "$scratch"' EXIT

grep -v '^\s*#' "$plan" | while read -r id test seed iterations step drain; do
  [[ -n ${id:-} ]] || continue
  if grep -q "^$id," "$journal"; then
    echo "$id: in the journal"
    continue
  fi
  cat >"$scenario" <<EOF
name: lab_convergence
dem:
  solver_iterations: $iterations
  contact:
    rolling_scale: 1.0
    friction_scale: 1.0
    adhesion_scale: 1.0
EOF
  case $test in
    box_flow) flags=(--box-flow-only --box-flow-particles 2700) ;;
    draw_down) flags=(--draw-down-only --draw-down-particles 8000) ;;
    *) echo "$plan: $id: test '$test' is neither box_flow nor draw_down" >&2; exit 2 ;;
  esac
  log=$dir/logs/$id.txt
  echo "$id: running ($test, seed $seed, $iterations iterations, step $step s, drain up to $drain s)"
  rc=0
  /usr/bin/time -f "cpu %U %S wall %e" -o "$log.time" "$bin" calibrate "$scenario" "${flags[@]}" \
    --seed "$seed" --lab-time-step "$step" --drain-max "$drain" --out "$scratch" >"$log.part" 2>&1 || rc=$?
  if ((rc != 0 && rc != 1)); then
    echo "$id: calibrate exited $rc (log: $log.part)" >&2
    exit 1
  fi
  mv "$log.part" "$log"
  read -r _ user sys _ wall <"$log.time"
  rm -f "$log.time"
  cpu=$(echo "$user + $sys" | bc)
  line=$(grep -E '^(box flow|draw-down) \(' "$log" | tail -n 1)
  angle= left= right= out= bounded=no
  if [[ $test == box_flow ]]; then
    angle=$(sed -n 's/.*, slope \([-0-9.e]*\) deg.*/\1/p' <<<"$line")
    out=$(sed -n 's/.*flowed out \([0-9]*\),.*/\1/p' <<<"$line")
  else
    left=$(sed -n 's/.*, flanks \([-0-9.e]*\) deg.*/\1/p' <<<"$line")
    right=$(sed -n 's/.* deg ([0-9]* bins[^)]*) and \([-0-9.e]*\) deg.*/\1/p' <<<"$line")
    angle=$(sed -n 's/.*, angle \([-0-9.e]*\) deg.*/\1/p' <<<"$line")
    out=$(sed -n 's/.*, drained \([0-9]*\),.*/\1/p' <<<"$line")
  fi
  grep -q 'too long for the box' "$log" && bounded=yes
  at_rest=yes
  grep -q 'NOT at rest' "$log" && at_rest=no
  load=$(cut -d' ' -f1 /proc/loadavg)
  echo "$id,$test,$seed,$iterations,$step,$drain,$commit,$version,$angle,$left,$right,$out,$bounded,$at_rest,$cpu,$wall,$load,$(date -u +%FT%TZ)" >>"$journal"
  echo "$id: angle $angle deg, out $out, at rest $at_rest, $cpu s CPU"
done
