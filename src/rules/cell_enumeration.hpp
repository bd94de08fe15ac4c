// The law of a value computed from one integer cell alone (analysis/integer_cells.hpp), by
// evaluating the value's original code at each integer the cell can take: a cell c = floor(x)
// of moments (m, v) per component takes k - 1, k, k + 1 (k the integer nearest m) with the
// probabilities that match m and v, which is exact where the cell takes at most two integers
// (x within a unit of its mean), the usual case at pixel scale. Gaussian rules cannot carry a
// hash of the cell: its tiny variance near a cell edge, times a hash's gain, became a uniform law
// several pixels into the cell (docs/rules.md, "Functions of an integer cell").
#pragma once

#include "rules/emitter.hpp"
#include "rules/rule_table.hpp"

#include <map>
#include <unordered_map>

namespace blc::rules {

class CellEnumeration {
public:
    explicit CellEnumeration(const std::unordered_map<ir::Id, ir::Id>& cellOf) : cellOf_(cellOf) {}

    // The moments of `value` (of cell `cell`) from the cell's law, where the law lies on three
    // integers per component, and `gaussian` (its rule's) where it spreads wider; from the law
    // alone if `alone` (some value of the cell has no rule), its probabilities renormalised
    // where it spreads wider. No linear part.
    Moments moments(Emitter& e, const Values& values, ir::Id value, ir::Id cell,
                    const Moments& gaussian, bool alone);

private:
    struct Law {
        std::vector<ir::Id> points;   // the cell's value at each point (float or vec2)
        std::vector<ir::Id> weights;  // each point's probability (float)
        ir::Id onThreeIntegers = 0;   // bool: every component's law fits k - 1, k, k + 1
    };
    const Law& law(Emitter& e, const Values& values, ir::Id cell);
    ir::Id at(Emitter& e, const Values& values, ir::Id value, ir::Id cell, std::size_t point);

    // The decorations of the original values (NoContraction under --exact), for their copies.
    void decorateLike(Emitter& e, ir::Id copy, ir::Id original);

    const std::unordered_map<ir::Id, ir::Id>& cellOf_;
    std::multimap<ir::Id, ir::Instruction> decorations_;  // by target, read on first use
    bool decorationsRead_ = false;
    std::map<ir::Id, Law> laws_;
    std::map<std::pair<ir::Id, std::size_t>, ir::Id> copies_;  // (value, point) -> its copy
};

}  // namespace blc::rules
