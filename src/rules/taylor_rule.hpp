// Rule #3 of Li et al. 2020 (docs/rules.md §5): a composite expression g of one varying scalar X,
// by the Taylor expansion of g about X's mean to second order, integrated against X's Gaussian
// confined to X's range [a, b]. The derivatives come by the chain rule, emitted as code beside
// the expression's values.
#pragma once

#include "rules/rule_sets.hpp"

namespace blc::rules {

// `base` with Rule #3 for every instruction whose derivatives it knows: such an instruction
// is the end of the expression made of it and the operands, transitively, that are such
// instructions of one scalar float under the same rule set; where that expression depends on
// more than one varying value (or a vector), the instruction takes li20's Rule #1.
RuleTables withTaylorExpansion(RuleTables base);

}  // namespace blc::rules
