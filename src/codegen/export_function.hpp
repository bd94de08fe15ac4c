// Turns a single-point kernel (the composer's wrapper with singlePoint) into a library module
// that exports the entry as a function: the kernel's loads of binding 0 become the function's
// parameters, its stores to binding 1 the returned value (and the `out` variance).
#pragma once

#include "blc/compiler.hpp"
#include "ir/module.hpp"

#include <string>

namespace blc::codegen {

Status exportFunction(ir::Module& module, const CompileOptions& options,
                      const EntrySignature& entry, const DiagnosticConsumer& sink);

// The exported function's name: NAME_bl for the band-limited kernel, NAME otherwise.
std::string exportedName(const EntrySignature& entry, Kernel kernel);
// Whether the entry's parameter p is smoothed.
bool isSmoothed(const EntrySignature& entry, std::size_t p);

}  // namespace blc::codegen
