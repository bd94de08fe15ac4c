// Names of the GLSL.std.450 extended instructions ("Sin", "Fma"), generated from the grammar.
#pragma once

#include <cstdint>

namespace blc::ir {

// nullptr for a number the grammar does not define.
const char* glslStd450Name(std::uint32_t instruction);

}  // namespace blc::ir
