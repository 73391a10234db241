#!/usr/bin/env bash
# Builds and tests VolumeSeeds under ASan+UBSan (every test) and under TSan (the threaded renderer tests).
# Usage: scripts/sanitize.sh [asan|tsan|all]   (environment: ASAN_BUILD, TSAN_BUILD, JOBS, TSAN_TESTS)
# TSan caveat: against Debian's libtbb (not built with TSan) the TSan stage reports the spawn and
# join of every parallel_for as races (see scripts/tsan.supp); until oneTBB is built with
# -fsanitize=thread, `scripts/sanitize.sh asan` is the stage that can gate.
# Exits non-zero when a test fails or any sanitizer report appears in the test output.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
which="${1:-all}"
jobs="${JOBS:-2}"
asan_build="${ASAN_BUILD:-$root/build-asan}"
tsan_build="${TSAN_BUILD:-$root/build-tsan}"
# Every test renders through oneTBB, so TSan gets a bounded, representative subset: the sample
# cache (fill, re-composite, unchanged, over budget, a fill cancelled from another thread), the
# overlay and matte paths, the uniform slabs (fresh and progressive), the CLI, and the bench
# smoke run, which drives every path on one set of caches. The convergence and stability
# sweeps are left out: under TSan's slowdown they alone would take most of the time budget
# and run the same threaded code.
tsan_tests="${TSAN_TESTS:-^(SampleCache|Overlay|MatteEdgeCases|Silhouette|Cli)\.|(^|/)UniformSlab\.|^vseeds_bench_smoke\$}"

# Lines that only a sanitizer prints; a match anywhere in the test output fails the run, even
# where a test harness swallowed the exit code.
reports='ERROR: AddressSanitizer|ERROR: LeakSanitizer|WARNING: ThreadSanitizer|runtime error:|SUMMARY: (Address|Thread|UndefinedBehavior|Leak)Sanitizer'

configure_and_build() {  # build_dir sanitizers
  cmake -S "$root" -B "$1" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVSEEDS_BUILD_UI=OFF \
        -DVSEEDS_SANITIZE="$2" >/dev/null
  cmake --build "$1" -j "$jobs"
}

# Runs ctest with extra arguments, keeps the full log, and fails on failures or reports.
run_ctest() {  # build_dir log_name ctest_args...
  local dir="$1" log="$1/$2"; shift 2
  local status=0
  (cd "$dir" && ctest --output-on-failure --timeout 900 -j "$jobs" "$@" --output-log "$log") || status=$?
  if grep -Eq "$reports" "$log"; then
    echo "sanitize: sanitizer reports in $log:" >&2
    grep -En "$reports" "$log" | head -40 >&2
    status=1
  fi
  return "$status"
}

failed=0
if [[ "$which" == all || "$which" == asan ]]; then
  echo "== ASan + UBSan: $asan_build"
  configure_and_build "$asan_build" "address;undefined"
  export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:strict_string_checks=1:check_initialization_order=1"
  # teem leaks inside its own reader on malformed headers (see tests/fuzz/lsan.supp); full
  # stacks are needed for the suppression to match.
  export LSAN_OPTIONS="suppressions=$root/tests/fuzz/lsan.supp:fast_unwind_on_malloc=0:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  run_ctest "$asan_build" ctest-asan.log || failed=1
  unset ASAN_OPTIONS LSAN_OPTIONS UBSAN_OPTIONS
fi
if [[ "$which" == all || "$which" == tsan ]]; then
  echo "== TSan: $tsan_build (tests matching: $tsan_tests)"
  configure_and_build "$tsan_build" "thread"
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$root/scripts/tsan.supp"
  run_ctest "$tsan_build" ctest-tsan.log -R "$tsan_tests" || failed=1
  unset TSAN_OPTIONS
fi
if ((failed)); then
  echo "sanitize: FAILED" >&2
  exit 1
fi
echo "sanitize: clean"
