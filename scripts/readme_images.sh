#!/usr/bin/env bash
# Makes the README's example images with blc's own commands: the checkerboard scene sampled once
# per pixel, its 1000-sample Gaussian ground truth, and the error between them.
set -euo pipefail
cd "$(dirname "$0")/.."
blc=./build/blc
out=docs/images
scene=shaders/checkerboard_none.glsl
"$blc" render "$scene" --mode original -o "$out/checkerboard_original.png"
"$blc" render "$scene" --mode groundtruth -o "$out/checkerboard_groundtruth.png"
"$blc" compare "$out/checkerboard_original.png" "$out/checkerboard_groundtruth.png" \
  --heatmap "$out/checkerboard_error.png"
