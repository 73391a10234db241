#!/usr/bin/env bash
# Sets everything up (packages, a strict-warnings build) and runs the whole test suite with CTest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${VSEEDS_BUILD_DIR:-$root/build}"
VSEEDS_STRICT=ON "$root/scripts/setup.sh" "$build"
cd "$build"
ctest --output-on-failure -j "$(nproc)" --timeout 900
