// Bitwise-exact float arithmetic: every float operation decorated NoContraction, as GLSL's
// `precise` does, so that neither spirv-opt nor the driver fuses or reorders it.
#pragma once

#include "ir/module.hpp"

namespace blc::frontend {

void forbidContraction(ir::Module& module);

}  // namespace blc::frontend
