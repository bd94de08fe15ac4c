#!/usr/bin/env bash
# Measures every scene at the protocol of shaders/README.md with blc's own commands: the error
# against 1000-sample ground truth (rms_8bit) and the time per frame relative to the original,
# for the original, supersampling at 4 and 16 samples, and the band-limited variant under each
# rule set. Prints two Markdown tables. Ground truth is cached in $BLC_CACHE (default:
# build/ground-truth); extra render options (-DHEIGHT_SCALE=3) come from the arguments.
set -euo pipefail
cd "$(dirname "$0")/.."
blc=./build/blc
cache=${BLC_CACHE:-build/ground-truth}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
methods=("original" "ss4" "ss16" "dorn" "yb18" "blc")

# The median frame time in ms that render --time printed.
frame_ms() { sed -n 's/^time: \([0-9.]*\) ms per frame.*/\1/p' "$1"; }
error_of() { "$blc" compare "$1" "$work/truth.exr" | sed -n 's/^rms_8bit //p'; }
options_of() {
  case $1 in
    original) echo "--mode original" ;;
    ss*) echo "--mode supersample --spp ${1#ss}" ;;
    *) echo "--mode bandlimited --rules $1 --fallback=mean" ;;
  esac
}

errors="| scene | $(printf '%s | ' "${methods[@]}")"
times="| scene | $(printf '%s | ' "${methods[@]:1}")"
errors_rule="|---|$(printf -- '---|%.0s' "${methods[@]}")"
times_rule="|---|$(printf -- '---|%.0s' "${methods[@]:1}")"
error_rows=""
time_rows=""
for pattern in checkerboard circles color_circles quadratic_sine zigzag; do
  for parallax in none bumps ripples; do
    scene=shaders/${pattern}_${parallax}.glsl
    "$blc" render "$scene" "$@" --mode groundtruth --cache "$cache" -o "$work/truth.exr" > /dev/null
    error_row="| ${pattern//_/ }, $parallax |"
    time_row=$error_row
    for method in "${methods[@]}"; do
      # shellcheck disable=SC2046 # the options are words
      "$blc" render "$scene" "$@" $(options_of "$method") --time \
        -o "$work/$method.exr" > "$work/$method.txt" 2> /dev/null
      error_row+=" $(error_of "$work/$method.exr") |"
      [ "$method" = original ] && continue
      time_row+=" $(awk -v a="$(frame_ms "$work/$method.txt")" \
        -v b="$(frame_ms "$work/original.txt")" 'BEGIN { printf "%.1fx", a / b }') |"
    done
    error_rows+="$error_row"$'\n'
    time_rows+="$time_row"$'\n'
  done
done
printf '%s\n%s\n%s\n' "$errors" "$errors_rule" "$error_rows"
printf '%s\n%s\n%s' "$times" "$times_rule" "$time_rows"
