// SPIR-V to GLSL through Debian's SPIRV-Cross. Kept apart from the rest of codegen: SPIRV-Cross
// ships its own copy of the SPIR-V headers, which cannot share a translation unit with
// SPIRV-Headers'.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace blc::codegen {

// GLSL 450 (desktop, not Vulkan-only) of a module with one entry point; nothing, with the
// reason in *error, if SPIRV-Cross refuses it.
std::optional<std::string> spirvToGlsl(std::vector<std::uint32_t> spirv, std::string* error);

}  // namespace blc::codegen
