#!/usr/bin/env bash
# Fetches real volumes for the loader tests from Debian packages into DEST (a cache folder):
# today the MR head KmeansTest_T1UCharRaw.nii.gz from insighttoolkit5-examples.
# Usage: tests/io/fetch_real_data.sh DEST   — never fails the build (tests/fetch_debian_files.sh).
set -euo pipefail
dest=${1:?usage: fetch_real_data.sh DEST}
exec "$(dirname "${BASH_SOURCE[0]}")/../fetch_debian_files.sh" insighttoolkit5-examples "$dest" KmeansTest_T1UCharRaw.nii.gz
