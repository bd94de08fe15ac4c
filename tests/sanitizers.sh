#!/usr/bin/env bash
# The test suite again, built with AddressSanitizer and UndefinedBehaviorSanitizer into
# build-asan/ (after ./setup.sh has installed the dependencies). Any report fails the test that
# raised it. Left out: the lint checks (the same sources), the zero-variance sweeps over the
# whole corpus (pipelines on lavapipe, the host code they run is covered by the rest) and the
# installed package's test (a project built without the sanitizers cannot link their libraries).
# Debian's glslang is built without RTTI, so UBSan's vptr check cannot link and is off.
set -euo pipefail
cd "$(dirname "$0")/.."
flags="-O1 -g1 -fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined"
flags+=" -fno-omit-frame-pointer"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" > build-asan.log 2>&1 ||
  { cat build-asan.log; exit 1; }
cmake --build build-asan
# intercept_tls_get_addr=0: LeakSanitizer read a stale dynamic-TLS entry of the main thread
# (bounds 0x62a2-0x2c000073a4, after the Vulkan driver's libraries came and went) and crashed
# ("Tracer caught signal 11") at the exit of cli.bench_handwritten_shape, reproducibly for some
# lengths of the build directory's path. Without the interception it skips dynamic TLS.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:intercept_tls_get_addr=0
export UBSAN_OPTIONS=print_stacktrace=1
ctest --test-dir build-asan --output-on-failure -j2 -E "^lint\.|^zero variance|^package\."
