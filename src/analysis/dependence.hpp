// Dependence analysis: which values of a function vary with the smoothed input. Everything else
// is deterministic and keeps its code as it is, with no variance code at all.
#pragma once

#include "ir/module.hpp"

#include <set>
#include <unordered_set>

namespace blc::analysis {

// The results in `function` that depend, through any chain of operands, on a load through a
// pointer into one of `sources` (variables holding the smoothed input).
std::unordered_set<ir::Id> varyingValues(const ir::Function& function,
                                         const std::set<ir::Id>& sources);

}  // namespace blc::analysis
