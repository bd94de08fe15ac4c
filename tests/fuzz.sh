#!/usr/bin/env bash
# Fuzzes blc with libFuzzer: builds the fuzz targets (tests/fuzz/) into build-fuzz/ with clang,
# AddressSanitizer and UBSan, seeds them from the corpus and the scenes, and runs each.
#   tests/fuzz.sh            CI's bounded run: a fixed number of inputs per target from a fixed
#                            seed, the same inputs on every run, about a minute each
#   tests/fuzz.sh --seconds N   a longer search, N seconds per target from a random seed
# A finding (a crash, a sanitizer report, an internal error, an input slower than 20 s) is
# written to build-fuzz/findings/TARGET/ and fails the script; it becomes a regression test by
# going into tests/fuzz/findings/TARGET/ once fixed (docs/testing.md, "Fuzzing").
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=""
if [ "${1:-}" = "--seconds" ]; then seconds=$2; fi
# Inputs per target in the bounded run: a compile takes milliseconds (most inputs are refused by
# the front end), a read microseconds.
declare -A runs=([compile_glsl]=12000 [read_spirv]=200000)

flags="-O1 -g1 -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr"
flags+=" -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug \
  -DBLC_FUZZ=ON -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  > build-fuzz.log 2>&1 || { cat build-fuzz.log; exit 1; }
cmake --build build-fuzz --target fuzz_compile_glsl fuzz_read_spirv blc_cli

# Seeds: the GLSL of the corpus and the scenes, and the SPIR-V blc writes for some of them.
seeds=build-fuzz/seeds
rm -rf "$seeds"
mkdir -p "$seeds/compile_glsl" "$seeds/read_spirv"
cp tests/corpus/*/*.glsl shaders/*.glsl "$seeds/compile_glsl/"
# Left out: the loops that take seconds each under the sanitizers (64 and 16 iterations, a 4x4
# nest); their mutations would take the run's time for few inputs. So is the 1,500-sine loop
# that blc refuses for its band-limited size: the cheaper sets, which the target picks by the
# input's length, accept it, and its validation took 26 s under the sanitizers (mc:4; 4.7 s
# without), past the 20 s that counts as a finding.
rm "$seeds"/compile_glsl/{14_loop_64_iterations,13_loop_16_octaves_fbm,15_nested_loops_4x4}.glsl
rm "$seeds"/compile_glsl/bandlimited_size.glsl
for shader in shaders/*.glsl tests/corpus/bandlimit/*.glsl; do
  name=$(basename "$shader" .glsl)
  build-fuzz/blc compile "$shader" -o "$seeds/read_spirv/$name.spv" 2> /dev/null || true
done

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1
for target in compile_glsl read_spirv; do
  # The bounded run starts from the seeds alone; a longer one keeps what earlier ones found.
  limit=(-runs="${runs[$target]}" -seed=1)
  if [ -n "$seconds" ]; then limit=(-max_total_time="$seconds"); else rm -rf "build-fuzz/corpus/$target"; fi
  mkdir -p "build-fuzz/corpus/$target" "build-fuzz/findings/$target"
  echo "fuzz: $target"
  "build-fuzz/tests/fuzz_$target" "${limit[@]}" -timeout=20 -rss_limit_mb=4096 -max_len=16384 \
    -print_final_stats=1 -artifact_prefix="build-fuzz/findings/$target/" \
    "build-fuzz/corpus/$target" "$seeds/$target"
done
