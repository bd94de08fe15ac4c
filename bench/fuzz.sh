#!/usr/bin/env bash
# The long fuzzing run: each fuzz target for SECONDS (default an hour) from a random seed,
# keeping the inputs earlier runs found in build-fuzz/corpus/ (tests/fuzz.sh, docs/testing.md).
set -euo pipefail
cd "$(dirname "$0")/.."
exec tests/fuzz.sh --seconds "${1:-3600}"
