// Range analysis (docs/rules.md §5): an interval for every component of every value of the
// straight-line entry function, from each instruction's range table and its operands'
// intervals (ends may be infinite), and for float vectors a bound on their length, which
// bounds their components and dot products (normalize gives 1, a reflection about a unit
// vector keeps the length). Sound: a value computed in float lies in its interval (the ends are
// widened by float rounding). A GLSL.std.450 function of one argument takes its interval from its
// record's facts (`facts`); the analysis reasons over several arguments itself.
#pragma once

#include "analysis/function_facts.hpp"
#include "ir/module.hpp"

#include <cmath>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace blc::analysis {

// Per component (one for a scalar).
using Range = std::vector<Interval>;

// The ranges of the results of `function`'s instructions; loads of inputs are unbounded, and so
// are the values in `unbounded` (angles the band-limited code carries unwrapped).
std::unordered_map<ir::Id, Range> valueRanges(const ir::Module& module,
                                              const ir::Function& function, FunctionFactsOf facts,
                                              const std::unordered_set<ir::Id>& unbounded = {});

// The values of `function` that only take integer values (in every component): those of
// integer types, the functions integral whatever their argument (floor, ceil, round), integers
// converted, and sums, differences, negations, products, mods, selects and the functions
// integral of integers (abs, min, max, clamp) of such values and of integral constants.
std::unordered_set<ir::Id> integerValues(const ir::Module& module, const ir::Function& function,
                                         FunctionFactsOf facts);

// The hull over a range's components; unbounded for an empty range (nothing known).
Interval hull(const Range& range);

// "[0, 1]", "(-inf, inf)", "[0, 0.5]" for a range: the hull over components when they differ.
std::string describe(const Range& range);

}  // namespace blc::analysis
