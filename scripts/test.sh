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

# With the sanitize stage too, the clang tree builds during the release ctest, at nice 19:
# that ctest keeps the cores only about half busy (its browser, netns and paced tests wait
# on other programs: 301 s of CPU in 276 s of wall on 2 cores, 2026-12-25), and a nice-19
# process yields the CPU to a test the moment the test wants it (CFS weight 15 against
# 1024), which is less than the tests already take from each other at -j. The sanitize
# stage waits for it and then runs the build again in the foreground (a no-op when the
# background one finished; its errors, if any, are shown there).
background_build=
stop_background_build() {
  [[ -n $background_build ]] && kill -- "-$background_build" 2>/dev/null
  background_build=
  return 0
}
trap stop_background_build EXIT

if [[ " $stages " == *" release "* ]]; then
  begin "release build and the whole suite"
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
  cmake --build build -j"$jobs"
  if [[ " $stages " == *" sanitize "* ]]; then
    configure_clang_tree ON >/dev/null
    # Its own process group (setsid), so that an early exit stops its compilers too. setsid
    # also starts a session, and with the kernel's autogroups (sched_autogroup_enabled, on
    # in Debian) CPU is shared between sessions first: a nice inside the session lowers it
    # only against its own processes, so a nice-19 build took a whole core from the tests
    # (two CPU-bound loops beside one in such a session: about half a core each, the
    # session's a whole one; 2026-12-25). The session's own autogroup nice (proc(5),
    # /proc/self/autogroup) is what yields the CPU to the tests (then 4 % for it).
    setsid -w bash -c 'echo 19 >/proc/self/autogroup 2>/dev/null || true
      exec nice -n 19 cmake --build build-clang -j"$1"' _ "$jobs" >build-clang/background-build.log 2>&1 &
    background_build=$!
  fi
  ctest --test-dir build -j"$jobs" --output-on-failure --timeout 900
  end release
fi

if [[ " $stages " == *" sanitize "* ]]; then
  begin "unit tests under ASan + UBSan"
  if [[ -n $background_build ]]; then
    wait "$background_build" || echo "test.sh: the background clang build failed; building again"
    background_build=
  else
    configure_clang_tree ON
  fi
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
  # One target per core at a time (each libFuzzer run is one process on one core); each
  # writes its output to its scratch folder's smoke.log and its exit status to smoke.rc,
  # printed in target order once all have ended.
  smoke_one() {
    local t=$1 name=${1%_fuzz} bin scratch
    bin=$(find build-clang/tests/fuzz -type f -name "$t" | head -n 1)
    scratch=build-clang/fuzz-smoke/$name
    local dirs=() dict=()
    for d in tests/fuzz/corpus/$name tests/fuzz/regressions/$name; do
      [[ -d $d ]] && dirs+=("$d")
    done
    [[ -f tests/fuzz/$name.dict ]] && dict=(-dict="tests/fuzz/$name.dict")
    # New inputs go to the scratch corpus (the first directory); a finding is written
    # as build-clang/fuzz-smoke/<target>/crash-* and fails the stage.
    local rc=0
    ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
      "$bin" "${dict[@]}" -runs="$runs" -max_total_time="$seconds" -max_len=8192 -timeout=30 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$scratch/" "$scratch/corpus" "${dirs[@]}" >"$scratch/smoke.log" 2>&1 || rc=$?
    echo "$rc" >"$scratch/smoke.rc"
  }
  for t in "${targets[@]}"; do
    scratch=build-clang/fuzz-smoke/${t%_fuzz}
    rm -rf "$scratch"
    mkdir -p "$scratch/corpus"
    while (($(jobs -rp | wc -l) >= jobs)); do wait -n || true; done
    echo "--- $t: $runs executions or $seconds s"
    smoke_one "$t" &
  done
  wait
  failed=()
  for t in "${targets[@]}"; do
    scratch=build-clang/fuzz-smoke/${t%_fuzz}
    echo "--- $t"
    tail -n 25 "$scratch/smoke.log"
    [[ $(cat "$scratch/smoke.rc" 2>/dev/null) == 0 ]] || failed+=("$t")
  done
  if ((${#failed[@]} > 0)); then
    echo "test.sh: fuzz findings or errors in: ${failed[*]} (build-clang/fuzz-smoke/<target>/)" >&2
    exit 1
  fi
  end fuzz
fi
