#!/usr/bin/env bash
# Reproduces the paper's figure on the CT head: normal rendering, a seed in the skull, the seed
# with a cut-away, and the slicer's view, as a 2x2 panel in assets/figures/paper_figure.png.
# Needs the built vseeds-render and ../shared/data/cthead; oiiotool is in openimageio-tools.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
render="${VSEEDS_RENDER:-$root/build/app/vseeds-render}"
scenes="$root/assets/scenes"
out="$root/assets/figures"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
"$render" "$scenes/cthead_normal.vseeds.json" -o "$tmp/1_normal.png"
"$render" "$scenes/cthead_seed.vseeds.json" -o "$tmp/2_seed.png"
"$render" "$scenes/cthead_cutaway.vseeds.json" -o "$tmp/3_cutaway.png" --slice-out "$tmp/4_slice.png"
oiiotool "$tmp/1_normal.png" "$tmp/2_seed.png" "$tmp/3_cutaway.png" "$tmp/4_slice.png" \
  --mosaic:pad=4 2x2 -o "$out/paper_figure.png"
echo "wrote $out/paper_figure.png"
