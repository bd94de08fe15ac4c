// Selects sunk below the code that reads them: f(select(c, a, b)) becomes select(c, f(a), f(b)),
// the same value, so that the band-limited mixture weighs f of each arm by P(c) instead of
// taking f of the mixture. A hash of one of two cells came out the average of every hash, and an
// edge of one of two shapes the edge of neither (docs/rules.md, "Selects sunk into their arms").
#pragma once

#include "ir/module.hpp"

#include <functional>
#include <unordered_set>

namespace blc::codegen {

// Rewrites the straight-line `block`: each select that `sinkable` accepts, with a condition that
// is one scalar bool (or a vector of it), is carried as its two arms through the instructions
// after it whose `varying` operands are all such arms of its condition, each copied once per
// arm, and is written where anything else reads it. At most `perCondition` copies are made for
// the selects of one condition, `total` in all. Returns the number of copies.
std::size_t sinkSelects(ir::Module& module, ir::Block& block,
                        const std::unordered_set<ir::Id>& varying,
                        const std::function<bool(const ir::Instruction&)>& sinkable,
                        std::size_t perCondition, std::size_t total);

}  // namespace blc::codegen
