#!/usr/bin/env bash
# Measures every scene at the protocol of shaders/README.md with blc's own commands: the error
# against 1000-sample ground truth (rms_8bit) and the time per frame relative to the original,
# for the original, supersampling at 4 and 16 samples, and the band-limited variant. Prints a
# Markdown table. Ground truth is cached in $BLC_CACHE (default: build/ground-truth).
set -euo pipefail
cd "$(dirname "$0")/.."
blc=./build/blc
cache=${BLC_CACHE:-build/ground-truth}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The median frame time in ms that render --time printed.
frame_ms() { sed -n 's/^time: \([0-9.]*\) ms per frame.*/\1/p' "$1"; }
error_of() { "$blc" compare "$1" "$work/truth.exr" | sed -n 's/^rms_8bit //p'; }

echo "| scene | original | supersample 4 | supersample 16 | band-limited | time: ss4 | ss16 | band-limited |"
echo "|---|---|---|---|---|---|---|---|"
for pattern in checkerboard circles color_circles quadratic_sine zigzag; do
  for parallax in none bumps ripples; do
    scene=shaders/${pattern}_${parallax}.glsl
    "$blc" render "$scene" --mode groundtruth --cache "$cache" -o "$work/truth.exr" > /dev/null
    "$blc" render "$scene" --mode original --time -o "$work/original.exr" > "$work/original.txt"
    "$blc" render "$scene" --mode supersample --spp 4 --time -o "$work/ss4.exr" > "$work/ss4.txt"
    "$blc" render "$scene" --mode supersample --spp 16 --time -o "$work/ss16.exr" > "$work/ss16.txt"
    "$blc" render "$scene" --mode bandlimited --time -o "$work/bl.exr" > "$work/bl.txt"
    base=$(frame_ms "$work/original.txt")
    ratio() { awk -v a="$(frame_ms "$1")" -v b="$base" 'BEGIN { printf "%.1fx", a / b }'; }
    echo "| ${pattern//_/ }, $parallax | $(error_of "$work/original.exr") | $(error_of "$work/ss4.exr")" \
         "| $(error_of "$work/ss16.exr") | $(error_of "$work/bl.exr") | $(ratio "$work/ss4.txt")" \
         "| $(ratio "$work/ss16.txt") | $(ratio "$work/bl.txt") |"
  done
done
