#!/usr/bin/env bash
# Regenerates the published benchmark: blc bench on the 15 scenes at the protocol of
# shaders/README.md (480 x 320, sigma 0.5 px, 1000-sample ground truth), with every rule set.
# The report goes to bench/report/: its results.md, results.csv and each scene's plot.svg are
# kept in the repository (results.md shows the plots; docs/report.md reads the report), its
# index.html and few hundred images are not; ground truth is cached in bench/report/cache between
# runs. Extra options are passed on: `bench/run.sh -DHEIGHT_SCALE=3 -o bench/report_h3` gives Li
# et al.'s height scale (kept in bench/report_h3/ likewise). bench/specular_taylor.json is the
# variant that takes Rule #3 on the specular line, bench/specular_gh.json the one that integrates
# it by 8-point quadrature along the input (gh:8; docs/results.md); bench/tuned/ and
# bench/tuned_ss16/ hold blc tune's variants of each scene (bench/tune.sh), measured as "tuned"
# and "tuned_ss16"; bench/tuned_h3/ those tuned at H = 3 (bench/tune.sh --h3), "tuned_h3", measured
# at both heights.
set -euo pipefail
cd "$(dirname "$0")/.."
scenes=()
for pattern in checkerboard circles color_circles quadratic_sine zigzag; do
  for parallax in none bumps ripples; do scenes+=("shaders/${pattern}_${parallax}.glsl"); done
done
./build/blc bench "${scenes[@]}" --methods blc,blc:independent,yb18,li20,li20:box,dorn,mc:16,bench/specular_taylor.json,bench/specular_gh.json,bench/tuned/,bench/tuned_ss16/,bench/tuned_h3/ \
  -o bench/report "$@"
# The clamped-domain kernels on the supplement's figure 1 (kept in bench/kernels/).
./build/blc bench --kernels -o bench/kernels
