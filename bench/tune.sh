#!/usr/bin/env bash
# Tunes a variant for each of the 15 scenes (blc tune, docs/tune.md) at the published benchmark's
# protocol; bench/run.sh then measures each directory of them as one method.
#   bench/tune.sh            the lowest error within 3x the original's time: bench/tuned/
#   bench/tune.sh --ss16     the cheapest variant within 16 samples' error on the scene (read
#                            from bench/report/results.csv), with gh:8, gh:4 and gh:2 among the
#                            choices (docs/tune.md): bench/tuned_ss16/
#   bench/tune.sh --h3       at Li et al.'s height scale H = 3 (-DHEIGHT_SCALE=3), the cheapest
#                            variant within 16 samples' error on a flat scene and 8 samples' on a
#                            parallax one (read from bench/report_h3/results.csv), with gh:16
#                            too among the choices: bench/tuned_h3/
#   --refine (after --ss16 or --h3, if given) starts each scene's search from its variant in
#                            the directory (blc tune --from) instead of from scratch.
# Each SCENE.json comes with its front in SCENE.front.json and the tune's printout in SCENE.txt.
# Ground truth comes from the benchmark's cache (bench/report/cache, bench/report_h3/cache).
# Other options are passed on to every tune (--budget 2x, --seconds 120, ...).
set -euo pipefail
cd "$(dirname "$0")/.."
dir=bench/tuned
report=bench/report
goal_of=()  # the supersampling whose error is the goal: (on a flat scene, on a parallax one)
choices=()
height=()
if [[ "${1:-}" == "--ss16" ]]; then
  dir=bench/tuned_ss16
  goal_of=(ss16 ss16)
  choices=(--choices blc,gh:8,gh:4,gh:2,blc:independent,li20:box,blc:linear,yb18,mean)
  shift
elif [[ "${1:-}" == "--h3" ]]; then
  dir=bench/tuned_h3
  report=bench/report_h3
  goal_of=(ss16 ss8)
  choices=(--choices blc,gh:16,gh:8,gh:4,gh:2,blc:independent,li20:box,blc:linear,yb18,mean)
  height=(-DHEIGHT_SCALE=3)
  shift
fi
refine=0
if [[ "${1:-}" == "--refine" ]]; then
  refine=1
  shift
fi
mkdir -p "$dir"
for pattern in checkerboard circles color_circles quadratic_sine zigzag; do
  for parallax in none bumps ripples; do
    scene="${pattern}_${parallax}"
    goal=()
    if [[ ${#goal_of[@]} == 2 ]]; then
      spp=${goal_of[1]}
      if [[ $parallax == none ]]; then spp=${goal_of[0]}; fi
      goal=(--target-error "$(awk -F, -v s="$scene" -v m="$spp" '$1 == s && $2 == m { print $5 }' "$report/results.csv")"
            "${choices[@]}")
    fi
    # blc reads the start before it writes the result over it.
    if [[ $refine == 1 && -f "$dir/$scene.json" ]]; then goal+=(--from "$dir/$scene.json"); fi
    echo "== $scene ${goal[*]}"
    ./build/blc tune "shaders/$scene.glsl" "${height[@]}" --cache "$report/cache" -o "$dir/$scene.json" "${goal[@]}" "$@" \
      | tee "$dir/$scene.txt"
  done
done
