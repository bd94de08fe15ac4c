#!/usr/bin/env bash
# Installs blc from BUILD into a temporary prefix and builds the two examples against that
# prefix alone (find_package(blc), blc::blc, blc_add_shader):
# - examples/library: the API's GLSL function, and the fragment shader and GLSL function that
#   blc_add_shader wrote, each compiled by glslangValidator inside a fragment shader;
# - examples/renderer: the default scene drawn by a Vulkan graphics pipeline on lavapipe with the
#   fragment shaders blc_add_shader wrote, original and band-limited, against `blc render`.
# Usage: install_and_use.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
source_dir=$1
build_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$source_dir/examples/library" -B "$work/build" -G Ninja \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/build" > "$work/build.log"
"$work/build/compile_to_glsl" "$source_dir/shaders/default.glsl" "$work/api_bl.glsl"
grep -q "^vec3 shade_bl(vec2 p, vec2 p_variance)$" "$work/api_bl.glsl"
grep -q "with the rules li20:box" "$work/build/default_bl.glsl"
# The GLSL functions inside the hand-written fragment shader of tests/glsl, the fragment shader
# as it is.
for function in "$work/api_bl.glsl" "$work/build/default_bl.glsl"; do
  mkdir -p "$work/include"
  cp "$function" "$work/include/default_bl.glsl"
  glslangValidator -V -I"$work/include" "$source_dir/tests/glsl/include_function.frag" \
    -o "$work/host.spv" > /dev/null
done
glslangValidator -V "$work/build/default_bl.frag" -o "$work/fragment.spv" > /dev/null
# A second build has nothing to do: the depfiles and outputs are in place.
cmake --build "$work/build" | grep -q "no work to do"

# Unoptimized: it draws one frame, and Vulkan's headers take long to optimize.
cmake -S "$source_dir/examples/renderer" -B "$work/renderer" -G Ninja \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Debug > "$work/configure_renderer.log"
cmake --build "$work/renderer" > "$work/build_renderer.log"
blc="$work/prefix/bin/blc"
size=240x160
for mode in original bandlimited; do
  fragment=$work/renderer/default.frag.spv
  if [ "$mode" = bandlimited ]; then fragment=$work/renderer/default_bl.frag.spv; fi
  "$work/renderer/blc_example_renderer" "$fragment" --size "$size" -o "$work/$mode.exr"
  "$blc" render "$source_dir/shaders/default.glsl" --mode "$mode" --size "$size" -o "$work/kernel_$mode.exr"
done
"$blc" render "$source_dir/shaders/default.glsl" --mode groundtruth --size "$size" -o "$work/truth.exr" > /dev/null
metric() { "$blc" compare "$1" "$2" | awk -v name="$3" '$1 == name { print $2 }'; }
# The fragment shader computes what the compute kernel computes: the same module but for
# glslang's folding of constants in double (docs/renderer.md), so to 1e-4 of the scene's [0, 1].
for mode in original bandlimited; do
  difference=$(metric "$work/$mode.exr" "$work/kernel_$mode.exr" max_abs)
  echo "$mode frame against blc render --mode $mode: max_abs $difference"
  awk -v d="$difference" 'BEGIN { exit !(d <= 1e-4) }'
done
# And filters: the band-limited frame is nearer ground truth than the original one, by the
# margin the bench measures on this scene (0.008 against 0.128 in rms_8bit at 480 x 320).
original=$(metric "$work/original.exr" "$work/truth.exr" rms_8bit)
bandlimited=$(metric "$work/bandlimited.exr" "$work/truth.exr" rms_8bit)
echo "rms_8bit against ground truth: original $original, band-limited $bandlimited"
awk -v o="$original" -v b="$bandlimited" 'BEGIN { exit !(b <= 0.25 * o) }'
echo "installed, found, linked and used: $(ls "$work/prefix/lib" | wc -l) libraries"
