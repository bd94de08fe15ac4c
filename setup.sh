#!/usr/bin/env bash
# Installs blc's build dependencies from Debian's archive (only those missing), then configures
# and builds into build/. Safe to run again: fast when everything is present.
# Extra CMake arguments: BLC_CMAKE_ARGS="-DBLC_WERROR=ON" ./setup.sh
set -euo pipefail
cd "$(dirname "$0")"

packages=(
  cmake ninja-build g++ pkgconf    # build
  glslang-dev glslang-tools         # GLSL front end
  spirv-tools spirv-headers         # optimizer passes, validator, headers
  libspirv-cross-c-shared-dev       # SPIRV-Cross's static libraries: GLSL out of SPIR-V
  libvulkan-dev mesa-vulkan-drivers # Vulkan loader and lavapipe, the CPU device
  vulkan-validationlayers           # validation in the test suite
  libopenimageio-dev libglm-dev     # images; double-precision references in tests
  catch2 llvm-14-tools              # unit tests, FileCheck
  nlohmann-json3-dev                # variant files
  libcli11-dev                      # the command line
  clang-format clang-tidy           # formatting and lint checks (ctest runs them)
  clang libclang-rt-14-dev          # the fuzz targets under libFuzzer (tests/fuzz.sh)
  chromium                          # only for the tests: the bench report's browser test
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo=sudo; fi
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# shellcheck disable=SC2086  # BLC_CMAKE_ARGS is a list of arguments
cmake -S . -B build -G Ninja ${BLC_CMAKE_ARGS:-} > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build
