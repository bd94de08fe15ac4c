// Turns a single-point kernel (the composer's wrapper with singlePoint) into a library module
// that exports the entry as a function: the kernel's loads of binding 0 become the function's
// parameters, its stores to binding 1 the returned value (and the `out` variance).
#pragma once

#include "blc/compiler.hpp"
#include "ir/module.hpp"

namespace blc::codegen {

Status exportFunction(ir::Module& module, const CompileOptions& options,
                      const EntrySignature& entry, const DiagnosticConsumer& sink);

}  // namespace blc::codegen
