// Range analysis (docs/rules.md §5): an interval for every component of every value of the
// straight-line entry function, from each instruction's range table and its operands'
// intervals (ends may be infinite), and for float vectors a bound on their length, which
// bounds their components and dot products (normalize gives 1, a reflection about a unit
// vector keeps the length). Sound: a value computed in float lies in its interval (the ends are
// widened by float rounding). Consumers' domains (sqrt, log and inversesqrt need
// [0, inf), pow's base [0, inf), asin and acos [-1, 1]) are reported beside, for the rules that
// treat a Gaussian as living on the domain.
#pragma once

#include "ir/module.hpp"

#include <cmath>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace blc::analysis {

struct Interval {
    double lo = -INFINITY;
    double hi = INFINITY;
    bool contains(double x) const { return x >= lo && x <= hi; }
    bool empty() const { return lo > hi; }
};

inline Interval intersect(Interval a, Interval b) {
    return {a.lo > b.lo ? a.lo : b.lo, a.hi < b.hi ? a.hi : b.hi};
}

// Per component (one for a scalar).
using Range = std::vector<Interval>;

// The ranges of the results of `function`'s instructions; loads of inputs are unbounded, and so
// are the values in `unbounded` (angles the band-limited code carries unwrapped).
std::unordered_map<ir::Id, Range> valueRanges(const ir::Module& module,
                                              const ir::Function& function,
                                              const std::unordered_set<ir::Id>& unbounded = {});

// The values of `function` that only take integer values (in every component): those of
// integer types, floor, ceil and round of anything, integers converted, and sums, differences,
// negations, products, mods, selects, abs, min, max and clamps of such values and of integral
// constants.
std::unordered_set<ir::Id> integerValues(const ir::Module& module, const ir::Function& function);

// The domain an instruction needs of its argument (GLSL.std.450 Sqrt: [0, inf)), if any.
bool argumentDomain(const ir::Instruction& inst, Interval* domain);

// The hull over a range's components; unbounded for an empty range (nothing known).
Interval hull(const Range& range);

// "[0, 1]", "(-inf, inf)", "[0, 0.5]" for a range: the hull over components when they differ.
std::string describe(const Range& range);

}  // namespace blc::analysis
