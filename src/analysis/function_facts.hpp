// Intervals, and what the analyses know of one GLSL.std.450 function. The facts belong to each
// function's record, which lives with its rules (src/rules/glsl_functions.cpp) above this layer;
// the caller of an analysis hands them down as a lookup (FunctionFactsOf).
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>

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
inline Interval negate(Interval a) { return {-a.hi, -a.lo}; }
inline Interval absolute(Interval a) {
    if (a.lo >= 0.0) return a;
    if (a.hi <= 0.0) return negate(a);
    return {0.0, a.hi > -a.lo ? a.hi : -a.lo};
}
// An increasing function applied to the ends.
template <typename F>
Interval increasing(Interval a, F f) {
    return {f(a.lo), f(a.hi)};
}

struct FunctionFacts {
    // The result's interval, per component, from its first argument's; nullptr where the range
    // analysis reasons over several arguments itself (min, clamp, fma, pow, length) or knows
    // nothing (the whole line). Float rounding is added by the analysis.
    Interval (*range)(Interval argument) = nullptr;
    // Where its first argument must lie (sqrt: [0, inf)), for the rules that confine a Gaussian.
    std::optional<Interval> domain = std::nullopt;
    double period = 0.0;              // f(x + period) = f(x) (sin: 2 pi, fract: 1); 0: none
    bool integral = false;            // an integer whatever its argument (floor, trunc)
    bool integralOfIntegers = false;  // an integer where its arguments are (abs, min, clamp)
    // An integer-valued function that jumps at k + stepsAt for every integer k: floor and ceil
    // at the integers, round half-way between.
    std::optional<float> stepsAt = std::nullopt;
    bool affine = false;        // a constant factor (degrees, radians)
    bool smooth = false;        // without kinks or jumps: a slope describes its dependence
    bool componentwise = true;  // component i of the result reads component i of each argument
};

// The facts of the GLSL.std.450 function numbered `function`; nullptr for a number without one.
using FunctionFactsOf = const FunctionFacts* (*)(std::uint32_t function);

}  // namespace blc::analysis
