#pragma once

#include <cstdint>
#include <span>

namespace blc_example {

// SPIR-V of fullscreen.vert, compiled and embedded at build time.
extern const std::span<const std::uint32_t> fullscreen_vert_spirv;

}  // namespace blc_example
