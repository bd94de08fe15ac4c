// The buffers of the compute kernels that the composer's wrapper declares, found in a module by
// their block names (src/ir/kernel_abi.hpp).
#pragma once

#include "ir/module.hpp"

#include <string>

namespace blc::codegen {

// The variable of the storage block whose type is named `block`, or 0.
ir::Id blockVariable(const ir::Module& module, const std::string& block);

}  // namespace blc::codegen
