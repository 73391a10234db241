#!/usr/bin/env bash
# Sets everything up (packages, a strict-warnings build) and runs every test: the CTest suites,
# a bounded fuzzing run of the header parsers, scene readers and label readers, and the suites again under ASan+UBSan and under
# TSan (scripts/sanitize.sh). Each stage's wall time is printed at the end.
# VSEEDS_QUICK=1 runs only the CTest suites (for a fast edit-test loop).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${VSEEDS_BUILD_DIR:-$root/build}"
source "$root/scripts/stage_timer.sh"
trap stages_report EXIT

stage "Setup and build ($build)"
"$root/scripts/setup.sh" "$build"

# A real MR volume from Debian's insighttoolkit5-examples (the test skips if it can't be had).
"$root/tests/io/fetch_real_data.sh" "$build/real-data"
# The Colin27 template and the AAL atlas from Debian's mricron-data, for the label map tests.
"$root/tests/labels/fetch_atlas_data.sh" "$build/real-data"

stage "CTest suites"
(cd "$build" && ctest --output-on-failure -j "$(nproc)" --timeout 900)

if [[ "${VSEEDS_QUICK:-0}" == 1 ]]; then exit 0; fi
stage "Fuzzing the header parsers, the scene readers and the label readers, 20 s per format"
"$root/tests/fuzz/run_fuzz.sh" 20
stage "Sanitizers (their own stage times above)"
JOBS="$(nproc)" "$root/scripts/sanitize.sh" all
