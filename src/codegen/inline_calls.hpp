// The runtime's calls in the band-limited entry replaced by the functions' bodies, in one pass
// over the entry (spirv-opt's inliner moves the rest of the caller's block once per call, which
// is quadratic in a straight-line entry of thousands of calls). The runtime functions were
// readied when blc was built: no calls, one return, parameters only loaded, locals in SSA form
// (tools/compile_runtime/prepare_runtime.hpp), so the inlined code needs no promotion after.
#pragma once

#include "ir/module.hpp"

namespace blc::codegen {

// Inlines every call in the function `entry` and removes the functions that were called. An
// argument passed through a variable that is stored once and only passed is read from the stored
// value. Throws std::logic_error on a callee that is not readied as above (a bug of blc).
void inlineCalls(ir::Module& module, ir::Id entry);

}  // namespace blc::codegen
