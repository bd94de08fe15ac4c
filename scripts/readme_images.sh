#!/usr/bin/env bash
# Makes the README's example images with blc's own commands: the checkerboard scene sampled once
# per pixel, its 1000-sample Gaussian ground truth, and the error between them. The error is
# measured on float images (EXR); the PNGs are for looking at.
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
