// Values that depend on the smoothed input only through one integer cell: a floor (ceil, round)
// of a varying value, and what is computed from that alone (a hash of the cell, a colour per
// cell). Their law is the cell's, a distribution over a few integers, so the band-limited code
// can evaluate them at each integer instead of through Gaussian rules (docs/rules.md, "Functions
// of an integer cell").
#pragma once

#include "analysis/function_facts.hpp"
#include "ir/module.hpp"

#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace blc::analysis {

struct IntegerCells {
    // A value computed from one cell alone -> the cell (the floor); a cell maps to itself.
    std::unordered_map<ir::Id, ir::Id> cellOf;
    // The components of its cell that such a value reads (bit i: component i): its law is
    // enumerated over those alone, 3 integers each (c.zw of a vec4 cell takes 9 points, not 81).
    std::unordered_map<ir::Id, std::uint32_t> cellComponents;
    // A composite some of whose components are of cells and others not -> those cells: copied
    // with a cell's values, as a value of the cell reads the cell's components from it.
    std::unordered_map<ir::Id, std::vector<ir::Id>> partlyOf;
    // The values of cells read by an instruction that depends on more than the cell (or
    // written out): where the band-limited code takes their law from the cell's. Cells
    // themselves are not among them (their rules are exact).
    std::unordered_set<ir::Id> frontier;

    // Values computed from a varying x and its cells together (a mix of the hashes of a cell's
    // corners by fract(x)): each is a smooth function of x on every piece between two edges of
    // the cells, and the band-limited code integrates it piece by piece (docs/rules.md, "Values
    // of a cell and its fraction").
    struct Piecewise {
        ir::Id source = 0;        // x
        bool onCell = false;      // depends on a cell of x
        bool onFraction = false;  // depends on x other than through a cell (fract(x), x - floor(x))
    };
    std::unordered_map<ir::Id, Piecewise> pieceOf;  // x's cells, fractions and what follows
    std::unordered_map<ir::Id, float> edgeOffset;   // x -> where its cells' edges lie: k + offset
    // The values on both a cell and the fraction of x read by code not on x alone (or written
    // out): where they take their law from the pieces.
    std::unordered_set<ir::Id> pieceFrontier;
};

// The cells of `function` among its `varying` values: the roundings (floor, ceil, round and
// roundEven: the functions whose facts say where they jump) of a float or vector that is not
// `integral` already (pieces: of a float or vec2).
IntegerCells integerCells(const ir::Module& module, const ir::Function& function,
                          const std::unordered_set<ir::Id>& varying,
                          const std::unordered_set<ir::Id>& integral, FunctionFactsOf facts);

}  // namespace blc::analysis
