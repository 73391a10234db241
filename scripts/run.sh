#!/usr/bin/env bash
# Sets everything up (packages, build) and opens the explorer on the built-in head phantom.
# Extra arguments go to the explorer: scripts/run.sh [VOLUME | SCENE.json]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${VSEEDS_BUILD_DIR:-$root/build}"
"$root/scripts/setup.sh" "$build"
if [ -x "$build/ui/vseeds" ]; then
  exec "$build/ui/vseeds" "$@"
fi
# Until the explorer is built, show the default scene as an image.
out="$build/default-scene.png"
"$build/app/vseeds-render" "$@" -o "$out" --stats "$build/default-scene.stats.json"
echo "rendered the default scene to $out"
