#!/usr/bin/env bash
# Installs the Debian packages VolumeSeeds needs (only the missing ones), then configures and builds.
# Usage: scripts/setup.sh [BUILD_DIR]   (environment: VSEEDS_STRICT=OFF, VSEEDS_SANITIZE=..., JOBS=N)
# run.sh and test.sh configure build/ identically (warnings as errors: the tree builds without
# warnings on Debian 12), so running one after the other rebuilds nothing.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"

mapfile -t wanted < <(grep -v '^\s*#' "$root/scripts/debian-packages.txt" | sed '/^\s*$/d')
missing=()
for pkg in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" \
      -DVSEEDS_STRICT="${VSEEDS_STRICT:-ON}" -DVSEEDS_SANITIZE="${VSEEDS_SANITIZE:-}" >/dev/null
cmake --build "$build" -j "${JOBS:-$(nproc)}"
