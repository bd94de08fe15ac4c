// Angles read only through functions of period 2 pi: an atan2 whose every use, through sums,
// negation, products or quotients by constants (and fma of them), ends in sin or cos of a whole
// number of its turns, or in fract or mod by a constant that a whole number of periods fills (a
// polar pattern's sin(6 a) or fract(a / 2 pi * 8)). For such a value atan2's cut at +-pi is
// invisible, and the band-limited code may take the angle about the means' direction unwrapped
// (docs/rules.md, "Angles").
#pragma once

#include "analysis/function_facts.hpp"
#include "ir/module.hpp"

#include <unordered_set>

namespace blc::analysis {

// The functions' periods come from `facts`.
std::unordered_set<ir::Id> periodicAngles(const ir::Module& module, const ir::Function& function,
                                          FunctionFactsOf facts);

}  // namespace blc::analysis
