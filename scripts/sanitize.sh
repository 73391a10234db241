#!/usr/bin/env bash
# Builds and tests VolumeSeeds under ASan+UBSan and under TSan (every test but the long sweeps
# and the CTest label "big": volumes of hundreds of MB, too slow under a sanitizer's slowdown).
# Usage: scripts/sanitize.sh [asan|tsan|all]   (environment: ASAN_BUILD, TSAN_BUILD, JOBS, TSAN_EXCLUDE)
# A TSan build runs the core's parallel loops on std::threads rather than through Debian's
# libtbb.so, which is not built with TSan (core/util/parallel_for.h says why).
# VSEEDS_BUILD_UI=OFF leaves out only the window: the explorer's GL-free core (ui/session: the
# render worker's hand-off between threads, the load job) and its tests are built and run here.
# Exits non-zero when a test fails or any sanitizer report appears in the test output.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
which="${1:-all}"
jobs="${JOBS:-2}"
asan_build="${ASAN_BUILD:-$root/build-asan}"
tsan_build="${TSAN_BUILD:-$root/build-tsan}"
# Under TSan every suite runs except the convergence and stability sweeps and the README's
# commands: under TSan's slowdown they alone would take most of CI's time, and they run the same
# threaded paths as the rest (the README's commands are the CLI's, which its own tests cover).
tsan_exclude="${TSAN_EXCLUDE:-^(Convergence|StabilitySweep|ReadmeCommands)\\.}"

# Lines that only a sanitizer prints; a match anywhere in the test output fails the run, even
# where a test harness swallowed the exit code.
source "$root/scripts/stage_timer.sh"
trap stages_report EXIT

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
  stage "ASan + UBSan build: $asan_build"
  configure_and_build "$asan_build" "address;undefined"
  stage "ASan + UBSan tests"
  export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:strict_string_checks=1:check_initialization_order=1"
  # teem leaks inside its own reader on malformed headers (see tests/fuzz/lsan.supp); full
  # stacks are needed for the suppression to match.
  export LSAN_OPTIONS="suppressions=$root/tests/fuzz/lsan.supp:fast_unwind_on_malloc=0:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  run_ctest "$asan_build" ctest-asan.log -LE big || failed=1
  unset ASAN_OPTIONS LSAN_OPTIONS UBSAN_OPTIONS
fi
if [[ "$which" == all || "$which" == tsan ]]; then
  stage "TSan build: $tsan_build"
  configure_and_build "$tsan_build" "thread"
  stage "TSan tests (all but those matching $tsan_exclude)"
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$root/scripts/tsan.supp"
  run_ctest "$tsan_build" ctest-tsan.log -E "$tsan_exclude" -LE big || failed=1
  unset TSAN_OPTIONS
fi
if ((failed)); then
  echo "sanitize: FAILED" >&2
  exit 1
fi
echo "sanitize: clean"
