#!/usr/bin/env bash
# clang-tidy on the C++ files a session's work changed (issue 26): the checks of
# scripts/tidy-checks.yaml (a small set the whole tree passes), over the .cc files changed
# since BASE and the .cc files that include a changed header. BASE defaults to the commit
# named in .ci/tidy-base: the previous landing (main's head when the session began; its own
# CI checked everything up to it), which each session writes there when it starts. A
# session that forgets leaves an older commit there, and more files are checked, never
# fewer. When that commit is missing or is no ancestor of HEAD, BASE is the newest commit
# at least 4 hours older than HEAD (a session is stopped at 3 hours; but a session that
# follows another within the hour re-checks its files: 137 files where the landing had 33,
# 2026-12-25).
# `all` checks every file.
#
#   scripts/tidy.sh BUILD_DIR [BASE|all]
# BUILD_DIR must hold compile_commands.json and the generated headers (a built tree).
# Exit 0 when every file passes, 1 on any finding or any file clang-tidy could not read
# (a missing compile command is an error too).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
build=$(realpath "${1:?usage: tidy.sh BUILD_DIR [BASE|all]}")
base=${2:-}
[[ -f $build/compile_commands.json ]] || { echo "tidy: no $build/compile_commands.json" >&2; exit 2; }
if [[ -z $base && -f .ci/tidy-base ]]; then
  marked=$(sed -n 's/^\([0-9a-f]\{7,40\}\)\b.*/\1/p' .ci/tidy-base | head -n 1)
  if [[ -n $marked ]] && git merge-base --is-ancestor "$marked" HEAD 2>/dev/null; then
    base=$marked
  else
    echo "tidy: .ci/tidy-base names no ancestor of HEAD; the 4-hour window instead"
  fi
fi
if [[ -z $base ]]; then
  head_time=$(git log -1 --format=%ct HEAD)
  base=$(git rev-list -1 --before="@$((head_time - 4 * 3600))" HEAD || true)
  [[ -n $base ]] || base=all
fi
mapfile -t all_sources < <(git ls-files '*.cc' | grep -v '^tests/fuzz/' || true)
if [[ $base == all ]]; then
  files=("${all_sources[@]}")
else
  mapfile -t changed < <(git diff --name-only --diff-filter=AMR "$base" HEAD -- '*.cc' '*.h')
  declare -A pick=()
  for f in "${changed[@]}"; do
    [[ $f == *.cc && $f != tests/fuzz/* ]] && pick[$f]=1
    if [[ $f == *.h ]]; then
      for s in $(git grep -l -F "#include \"$f\"" -- '*.cc' | grep -v '^tests/fuzz/' || true); do pick[$s]=1; done
    fi
  done
  files=("${!pick[@]}")
fi
if ((${#files[@]} == 0)); then
  echo "tidy: no C++ file changed since $base"
  exit 0
fi
echo "tidy: ${#files[@]} files (changed since $base)"
# The size rule is for the code; a test's body may be a long table of cases.
config=$(cat "$top/scripts/tidy-checks.yaml")
test_config=$(sed 's/^  readability-function-size$/  -readability-function-size/' "$top/scripts/tidy-checks.yaml")
: >"$build/tidy.log"
printf '%s\n' "${files[@]}" | grep -v '^tests/' | sort | xargs -r -P "$(nproc)" -n 4 \
  clang-tidy -p "$build" --quiet --config="$config" >>"$build/tidy.log" 2>&1 || true
printf '%s\n' "${files[@]}" | grep '^tests/' | sort | xargs -r -P "$(nproc)" -n 4 \
  clang-tidy -p "$build" --quiet --config="$test_config" >>"$build/tidy.log" 2>&1 || true
if grep -q 'warning:\|error:\|Error while processing\|Skipping' "$build/tidy.log"; then
  grep -A3 'warning:\|error:' "$build/tidy.log" | head -200
  echo "tidy: findings (full list: $build/tidy.log)"
  exit 1
fi
echo "tidy: pass"
