#!/usr/bin/env bash
# Tunes a variant for each of the 15 scenes (blc tune, docs/tune.md) at the published benchmark's
# protocol; bench/run.sh then measures each directory of them as one method.
#   bench/tune.sh            the lowest error within 3x the original's time: bench/tuned/
#   bench/tune.sh --ss16     the cheapest variant within 16 samples' error on the scene (read
#                            from bench/report/results.csv), with gh:8, gh:4 and gh:2 among the
#                            choices (docs/tune.md): bench/tuned_ss16/
#   --refine (after --ss16, if given) starts each scene's search from its variant in the
#                            directory (blc tune --from) instead of from scratch.
# Each SCENE.json comes with its front in SCENE.front.json and the tune's printout in SCENE.txt.
# Ground truth comes from the benchmark's cache (bench/report/cache). Other options are passed
# on to every tune (--budget 2x, --seconds 120, ...).
set -euo pipefail
cd "$(dirname "$0")/.."
dir=bench/tuned
ss16=0
refine=0
if [[ "${1:-}" == "--ss16" ]]; then
  dir=bench/tuned_ss16
  ss16=1
  shift
fi
if [[ "${1:-}" == "--refine" ]]; then
  refine=1
  shift
fi
mkdir -p "$dir"
for pattern in checkerboard circles color_circles quadratic_sine zigzag; do
  for parallax in none bumps ripples; do
    scene="${pattern}_${parallax}"
    goal=()
    if [[ $ss16 == 1 ]]; then
      goal=(--target-error "$(awk -F, -v s="$scene" '$1 == s && $2 == "ss16" { print $5 }' bench/report/results.csv)"
            --choices blc,gh:8,gh:4,gh:2,blc:independent,li20:box,blc:linear,yb18,mean)
    fi
    # blc reads the start before it writes the result over it.
    if [[ $refine == 1 && -f "$dir/$scene.json" ]]; then goal+=(--from "$dir/$scene.json"); fi
    echo "== $scene ${goal[*]}"
    ./build/blc tune "shaders/$scene.glsl" --cache bench/report/cache -o "$dir/$scene.json" "${goal[@]}" "$@" \
      | tee "$dir/$scene.txt"
  done
done
