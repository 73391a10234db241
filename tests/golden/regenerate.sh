#!/bin/sh
# Rewrites tests/golden/expected/ after a deliberate change to the images, through the golden test's own code.
#
#   tests/golden/regenerate.sh [PATH_TO_vseeds-render] [gtest arguments, e.g. --gtest_filter=*cutaway]
#
# The renderer defaults to the one the test binary was built with. The test binary is
# $VSEEDS_GOLDEN_TESTS, else build/tests/golden/vseeds_golden_tests in this checkout. Each case
# is rendered exactly as the test renders it; a case whose render paths are not the ones it
# claims writes nothing and fails, and an image whose pixels did not change is left untouched.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
tests=${VSEEDS_GOLDEN_TESTS:-$repo/build/tests/golden/vseeds_golden_tests}
if [ ! -x "$tests" ]; then
  echo "regenerate.sh: no test binary at $tests: build the target vseeds_golden_tests or set VSEEDS_GOLDEN_TESTS" >&2
  exit 2
fi
if [ $# -gt 0 ] && [ "${1#--}" = "$1" ]; then
  if [ ! -x "$1" ]; then
    echo "regenerate.sh: $1 is not an executable vseeds-render" >&2
    exit 2
  fi
  VSEEDS_GOLDEN_RENDER=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
  export VSEEDS_GOLDEN_RENDER
  shift
fi
# This folder, not the one the test binary was configured from, receives the images.
VSEEDS_GOLDEN_DIR=$here VSEEDS_GOLDEN_REGENERATE=1 "$tests" "$@"
echo "regenerate.sh: expected images now (review with git diff --stat; a skipped case kept its old image):"
du -ch "$here"/expected/*.exr | tail -n 1
