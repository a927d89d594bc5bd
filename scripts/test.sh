#!/usr/bin/env bash
# The whole test suite from a fresh clone: installs what is missing, builds (Release) and
# runs every test with ctest. This is the README's second command and what CI runs.
#
# Then the reliability stages (docs/reliability.md), in one clang tree (build-clang/):
#   2. sanitize: the unit tests built with ASan + UBSan (the browser, netns, study, slow,
#      liggghts and mpi labels left out: those drive other programs, and run in stage 1),
#      any sanitizer report fatal;
#   3. tidy: clang-tidy (scripts/tidy-checks.yaml) on the C++ files a session changed,
#      with the clang tree's compile commands (scripts/tidy.sh);
#   4. fuzz: the libFuzzer targets, each run for SAMPLELINE_FUZZ_RUNS executions (default
#      20000) or SAMPLELINE_FUZZ_SECONDS (default 30), whichever ends first, from its seeds
#      and reproducers.
# SAMPLELINE_TEST_STAGES selects stages (default "release sanitize tidy fuzz"); each stage prints
# its wall time. SAMPLELINE_SKIP_SETUP=1 skips scripts/setup.sh (a machine that has
# everything, offline).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
stages=${SAMPLELINE_TEST_STAGES:-release sanitize tidy fuzz}
jobs=$(nproc)

stage_start=0
begin() {
  stage_start=$(date +%s)
  echo "=== test.sh: $1"
}
end() { echo "=== test.sh: $1 took $(($(date +%s) - stage_start)) s"; }

[[ ${SAMPLELINE_SKIP_SETUP:-0} == 1 ]] || ./scripts/setup.sh

if [[ " $stages " == *" release "* ]]; then
  begin "release build and the whole suite"
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
  cmake --build build -j"$jobs"
  ctest --test-dir build -j"$jobs" --output-on-failure --timeout 900
  end release
fi

# The sanitize and fuzz stages share one clang tree, build-clang/: every target compiled
# with ASan + UBSan and libFuzzer's coverage (-O1, line tables). With the sanitize stage it
# holds the unit tests and the *_fuzz binaries, built once for both stages; the fuzz stage
# alone configures it without tests and builds only the fuzz targets.
configure_clang_tree() {
  cmake -S . -B build-clang -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 \
    -DSAMPLELINE_FUZZ=ON -DSAMPLELINE_BUILD_TESTS="$1" -DSAMPLELINE_BUILD_BENCHMARKS=OFF
}

if [[ " $stages " == *" sanitize "* ]]; then
  begin "unit tests under ASan + UBSan"
  configure_clang_tree ON
  cmake --build build-clang -j"$jobs"
  # halt_on_error: the first report ends the test (and fails it); UBSan is built without
  # recovery too. Leaks are reported (a test that leaks fails).
  ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1 \
    UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    LSAN_OPTIONS=suppressions="$top/scripts/lsan.supp":print_suppressions=0 \
    ctest --test-dir build-clang -j"$jobs" --output-on-failure --timeout 1800 \
    -LE 'browser|netns|study|slow|liggghts|mpi'
  end sanitize
fi

if [[ " $stages " == *" tidy "* ]]; then
  begin "clang-tidy on the changed files"
  [[ -f build-clang/compile_commands.json ]] || configure_clang_tree OFF
  # The generated LCM headers must exist for the files that include them.
  cmake --build build-clang -j"$jobs" --target sampleline_lcm_cpp
  ./scripts/tidy.sh build-clang
  end tidy
fi

if [[ " $stages " == *" fuzz "* ]]; then
  begin "fuzz smoke run"
  [[ " $stages " == *" sanitize "* ]] || configure_clang_tree OFF
  mapfile -t targets < <(cmake --build build-clang --target help | sed -n 's/^\([a-z_]*_fuzz\): .*/\1/p')
  if ((${#targets[@]} == 0)); then
    echo "test.sh: no fuzz targets found" >&2
    exit 1
  fi
  cmake --build build-clang -j"$jobs" --target "${targets[@]}"
  runs=${SAMPLELINE_FUZZ_RUNS:-20000}
  seconds=${SAMPLELINE_FUZZ_SECONDS:-30}
  for t in "${targets[@]}"; do
    name=${t%_fuzz}
    bin=$(find build-clang/tests/fuzz -type f -name "$t" | head -n 1)
    scratch=build-clang/fuzz-smoke/$name
    rm -rf "$scratch"
    mkdir -p "$scratch"
    dirs=()
    for d in tests/fuzz/corpus/$name tests/fuzz/regressions/$name; do
      [[ -d $d ]] && dirs+=("$d")
    done
    dict=()
    [[ -f tests/fuzz/$name.dict ]] && dict=(-dict="tests/fuzz/$name.dict")
    echo "--- $t: $runs executions or $seconds s"
    # New inputs go to the scratch corpus (the first directory); a finding is written
    # as build-clang/fuzz-smoke/<target>/crash-* and fails the stage.
    ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
      "$bin" "${dict[@]}" -runs="$runs" -max_total_time="$seconds" -max_len=8192 -timeout=30 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$scratch/" "$scratch" "${dirs[@]}"
  done
  end fuzz
fi
