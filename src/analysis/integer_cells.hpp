// Values that depend on the smoothed input only through one integer cell: a floor (ceil, round)
// of a varying value, and what is computed from that alone (a hash of the cell, a colour per
// cell). Their law is the cell's, a distribution over a few integers, so the band-limited code
// can evaluate them at each integer instead of through Gaussian rules (docs/rules.md, "Functions
// of an integer cell").
#pragma once

#include "ir/module.hpp"

#include <unordered_map>
#include <unordered_set>

namespace blc::analysis {

struct IntegerCells {
    // A value computed from one cell alone -> the cell (the floor); a cell maps to itself.
    std::unordered_map<ir::Id, ir::Id> cellOf;
    // The values of cells read by an instruction that depends on more than the cell (or
    // written out): where the band-limited code takes their law from the cell's. Cells
    // themselves are not among them (their rules are exact).
    std::unordered_set<ir::Id> frontier;
};

// The cells of `function` among its `varying` values: floor, ceil, round and roundEven of a
// float or vec2 that is not `integral` already.
IntegerCells integerCells(const ir::Module& module, const ir::Function& function,
                          const std::unordered_set<ir::Id>& varying,
                          const std::unordered_set<ir::Id>& integral);

}  // namespace blc::analysis
