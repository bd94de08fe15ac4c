// The runtime atomics (runtime/bandlimit_atomics.glsl) compiled to SPIR-V when blc was built
// (tools/compile_runtime).
#pragma once

#include <cstdint>
#include <span>

namespace blc::rules {

std::span<const std::uint32_t> runtimeSpirv();

}  // namespace blc::rules
