#!/usr/bin/env bash
# Copies named files out of a Debian package into DEST (a cache folder) for the tests that use
# real data: apt-get download, dpkg-deb -x, then each FILE found by name inside the package.
# Usage: tests/fetch_debian_files.sh PACKAGE DEST FILE...   — never fails the build: without the
# package (no network, no apt) or a file, it says so and exits 0, and the tests needing it skip.
set -euo pipefail

package=${1:?usage: fetch_debian_files.sh PACKAGE DEST FILE...}
dest=${2:?usage: fetch_debian_files.sh PACKAGE DEST FILE...}
shift 2
mkdir -p "$dest"
missing=()
for file in "$@"; do
  [[ -s "$dest/$file" ]] || missing+=("$file")
done
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "fetch: $* already in $dest"
  exit 0
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if ! (cd "$work" && apt-get download "$package" >"$work/apt.log" 2>&1); then
  echo "fetch: apt-get download $package failed; the tests using ${missing[*]} will skip:"
  tail -n 3 "$work/apt.log" | sed 's/^/  /'
  exit 0
fi
dpkg-deb -x "$work"/"$package"_*.deb "$work/root"
for file in "${missing[@]}"; do
  found=$(find "$work/root" -name "$file" -print -quit)
  if [[ -z "$found" ]]; then
    echo "fetch: $file is not in $package any more; the tests using it will skip"
    continue
  fi
  cp "$found" "$dest/$file"
  echo "fetch: wrote $dest/$file"
done
