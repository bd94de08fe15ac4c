#!/usr/bin/env bash
# Tunes a variant for each of the 15 scenes (blc tune, docs/tune.md) at the published benchmark's
# protocol and keeps them in bench/tuned/SCENE.json, each with its front in SCENE.front.json and
# the tune's printout in SCENE.txt; bench/run.sh then measures them as the method "tuned".
# Ground truth comes from the benchmark's cache (bench/report/cache) when it is there. Extra
# options are passed on to every tune (--budget 2x, --seconds 120, ...).
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p bench/tuned
for pattern in checkerboard circles color_circles quadratic_sine zigzag; do
  for parallax in none bumps ripples; do
    scene="${pattern}_${parallax}"
    echo "== $scene"
    ./build/blc tune "shaders/$scene.glsl" --cache bench/report/cache -o "bench/tuned/$scene.json" "$@" \
      | tee "bench/tuned/$scene.txt"
  done
done
