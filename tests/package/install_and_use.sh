#!/usr/bin/env bash
# Installs blc from BUILD into a temporary prefix, builds examples/library against that prefix
# alone (find_package(blc), blc::blc, blc_add_shader) and checks what it makes: the API's GLSL
# function, and the fragment shader and GLSL function blc_add_shader wrote, each compiled by
# glslangValidator inside a fragment shader. Usage: install_and_use.sh SOURCE_DIR BUILD_DIR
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
echo "installed, found, linked and used: $(ls "$work/prefix/lib" | wc -l) libraries"
