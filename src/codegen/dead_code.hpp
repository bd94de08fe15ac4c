// The band-limited entry's values that nothing reads, removed before the runtime's calls are
// inlined: a rule that integrates a composite (the step of a fract, the square of a fract) reads
// the argument, not the moments of the inner instruction, which the transform still emits for
// every varying instruction. Lavapipe keeps such code once inlined (its loops and early returns
// are control flow, not values), and pays for it on every pixel.
#pragma once

#include "ir/module.hpp"

#include <cstddef>

namespace blc::codegen {

// Removes from the function `entry` every instruction whose result no kept instruction reads,
// calls of the module's functions included (the runtime's: parameters only loaded, so calls
// have no effect but their result), and the Function variables nothing kept reads, with their
// stores. Stores elsewhere, control flow and atomics are kept, with all they read. Their
// decorations and names go with them, and the functions only removed calls called. Returns the
// number of instructions removed.
std::size_t removeDeadCode(ir::Module& module, ir::Id entry);

}  // namespace blc::codegen
