#!/usr/bin/env bash
# Tunes a variant for each corpus program with one vec2 input (docs/results.md, "The corpus
# programs") at 240 x 160 and keeps them in bench/tuned_corpus/NAME.json (with NAME.front.json
# and the printout NAME.txt), then measures them beside blc and li20 as the method
# "tuned_corpus" into corpus_report/ (not kept). Extra options are passed on to every tune.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p bench/tuned_corpus
programs=$(grep -l "shade(vec2 [a-zA-Z_]*)" tests/corpus/normalize/*.glsl tests/corpus/bandlimit/*.glsl | grep -v integer_hash)
for program in $programs; do
  name=$(basename "$program" .glsl)
  echo "== $name"
  ./build/blc tune "$program" --size 240x160 --seconds 30 --cache corpus_report/cache \
    -o "bench/tuned_corpus/$name.json" "$@" | tee "bench/tuned_corpus/$name.txt"
done
# shellcheck disable=SC2086
./build/blc bench $programs --methods blc,li20,bench/tuned_corpus/ --size 240x160 --gt-spp 1000 -o corpus_report
