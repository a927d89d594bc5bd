#!/usr/bin/env bash
# clang-tidy on the C++ files a session's work changed (issue 26): the checks of
# scripts/tidy-checks.yaml (a small set the whole tree passes), over the .cc files changed
# since BASE and the .cc files that include a changed header. BASE defaults to the newest
# commit at least 4 hours older than HEAD: a session is stopped at 3 hours and CI runs once
# per session on what it landed, so every commit of that landing is newer, with an hour to
# spare (a window of a day re-checked the sessions before it: 243 files, 4 minutes, after
# the renovation).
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
