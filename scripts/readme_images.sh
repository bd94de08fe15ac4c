#!/usr/bin/env bash
# Makes the README's example images with blc's own commands: the checkerboard scene sampled once
# per pixel, its band-limited variant and 16 samples per pixel, its 1000-sample Gaussian ground
# truth, and the errors against it. The errors are measured on float images (EXR) and printed;
# the PNGs are for looking at.
set -euo pipefail
cd "$(dirname "$0")/.."
blc=./build/blc
out=docs/images
scene=shaders/checkerboard_none.glsl
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$blc" render "$scene" --mode original -o "$out/checkerboard_original.png"
"$blc" render "$scene" --mode original -o "$work/original.exr"
"$blc" render "$scene" --mode groundtruth --cache "$work" -o "$out/checkerboard_groundtruth.png"
"$blc" render "$scene" --mode groundtruth --cache "$work" -o "$work/truth.exr"
"$blc" compare "$work/original.exr" "$work/truth.exr" --heatmap "$out/checkerboard_error.png"
for mode in bandlimited supersample; do
  "$blc" render "$scene" --mode "$mode" -o "$out/checkerboard_$mode.png"
  "$blc" render "$scene" --mode "$mode" -o "$work/$mode.exr"
  echo "$mode:"
  "$blc" compare "$work/$mode.exr" "$work/truth.exr" --heatmap "$out/checkerboard_${mode}_error.png"
done
