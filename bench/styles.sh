#!/usr/bin/env bash
# The styles corpus (tests/corpus/styles/: shaders as people write them, at pixel scale) as
# scenes at 240 x 160 with 1000-sample ground truth, blc and li20 beside the original and 16
# supersamples. The report goes to bench/report_styles/ (its results.md and results.csv are
# kept; docs/results.md, "The styles corpus", reads them); ground truth is cached in
# bench/report_styles/cache. Extra options are passed on.
set -euo pipefail
cd "$(dirname "$0")/.."
./build/blc bench tests/corpus/styles/*.glsl --methods blc,li20,mc:16 --size 240x160 --gt-spp 1000 \
  --cache bench/report_styles/cache -o bench/report_styles "$@"
