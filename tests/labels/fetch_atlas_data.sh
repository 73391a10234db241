#!/usr/bin/env bash
# Fetches a real scan and atlas for the label map tests from Debian's mricron-data into DEST:
# the Colin27 template ch2.nii.gz and the AAL atlas aal.nii.gz with its names (.txt) and colours (.lut).
# Usage: tests/labels/fetch_atlas_data.sh DEST   — never fails the build (tests/fetch_debian_files.sh).
set -euo pipefail
dest=${1:?usage: fetch_atlas_data.sh DEST}
exec "$(dirname "${BASH_SOURCE[0]}")/../fetch_debian_files.sh" mricron-data "$dest" \
  ch2.nii.gz aal.nii.gz aal.nii.txt aal.nii.lut
