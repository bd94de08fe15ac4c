// SPIR-V assembly text and validation, through SPIRV-Tools' public API.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace blc::ir {

// The SPIR-V environment blc targets: Vulkan 1.1 (SPIR-V 1.3).
std::string disassemble(const std::vector<std::uint32_t>& words);
std::optional<std::vector<std::uint32_t>> assemble(const std::string& text, std::string* error);
// Empty when valid; otherwise the validator's messages. A library (a module of exported
// functions, capability Linkage) is validated as SPIR-V 1.3 outside Vulkan, which has no Linkage.
std::string validate(const std::vector<std::uint32_t>& words, bool library = false);

}  // namespace blc::ir
