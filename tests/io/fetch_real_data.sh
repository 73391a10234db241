#!/usr/bin/env bash
# Fetches real volumes for the loader tests from Debian packages into DEST (a cache folder):
# today the MR head KmeansTest_T1UCharRaw.nii.gz from insighttoolkit5-examples.
# Usage: tests/io/fetch_real_data.sh DEST   — never fails the build: without the package
# (no network, no apt), it says so and exits 0, and the tests that need the file skip.
set -euo pipefail

dest=${1:?usage: fetch_real_data.sh DEST}
file=KmeansTest_T1UCharRaw.nii.gz
mkdir -p "$dest"
if [[ -s "$dest/$file" ]]; then
  echo "fetch_real_data: $dest/$file already present"
  exit 0
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if ! (cd "$work" && apt-get download insighttoolkit5-examples >"$work/apt.log" 2>&1); then
  echo "fetch_real_data: apt-get download insighttoolkit5-examples failed; real-NIfTI test will skip:"
  tail -n 3 "$work/apt.log" | sed 's/^/  /'
  exit 0
fi
dpkg-deb -x "$work"/insighttoolkit5-examples_*.deb "$work/root"
found=$(find "$work/root" -name "$file" -print -quit)
if [[ -z "$found" ]]; then
  echo "fetch_real_data: $file is not in insighttoolkit5-examples any more; real-NIfTI test will skip"
  exit 0
fi
cp "$found" "$dest/$file"
echo "fetch_real_data: wrote $dest/$file"
