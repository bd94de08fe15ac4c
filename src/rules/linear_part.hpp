// Arithmetic on the linear parts of values (Moments::linear): the coefficients g of a value on
// the smoothed inputs' independent standard normals, from which covariances follow as
// Cov(a, b) = g_a . g_b (docs/correlation.md). An empty part stands for zero coefficients; so
// does a 0 entry. With empty parts every function here emits nothing and returns 0 or empty, so
// a rule written with them emits, for untracked operands, exactly its independent form.
#pragma once

#include "rules/emitter.hpp"

#include <functional>
#include <vector>

namespace blc::rules {

using ir::Id;
using Linear = std::vector<Id>;

// The i-th coefficient, 0 beyond an empty part.
inline Id coefficient(const Linear& g, std::size_t i) { return i < g.size() ? g[i] : 0; }

// Cov(a, b) per component: g_a . g_b (of two different values: one value's residual is not
// independent of itself).
Id covariance(Emitter& e, const Moments& a, const Moments& b);

// |g|^2 per component.
Id squaredNorm(Emitter& e, const Linear& g);

// max(0, var - |g|^2): the variance not explained by the inputs, per component.
Id residual(Emitter& e, const Moments& x);

// Each coefficient mapped by `f` (which is given a real id: zeros are materialized as `type`).
Linear eachCoefficient(const Linear& g, const std::function<Id(Id)>& f);

// ca g_a + cb g_b for factors of the coefficients' type (0: the term is absent; for a factor
// of 1 pass `one`). The types of the two parts must agree.
Linear combine(Emitter& e, Id ca, const Linear& ga, Id cb, const Linear& gb);
Linear plus(Emitter& e, const Linear& a, const Linear& b);
Linear minus(Emitter& e, const Linear& a, const Linear& b);
Linear scaled(Emitter& e, const Linear& g, Id factor);

// The linear part of f(X) from X's and the regression slope beta = Cov(f(X), X) / Var(X): the
// runtime's blc_<f>_slope beside the rule's blc_<f>_moments `function`, called per component
// with the same `args`, and held so that the linear part never carries more variance than f(X)
// has (blc_linear_slope). Empty for an untracked X.
Linear throughSlope(Emitter& e, const char* function, const std::vector<Id>& args, const Moments& x,
                    const Moments& result, Id type);

// The moments of the runtime's blc_<f>_moments `function` per component of `type`, with the
// linear part of the result through its slope where x has one: in one call of blc_<f>_linear
// (mean, variance and slope) where the runtime has it, so that their shared work is done once.
Moments momentsWithSlope(Emitter& e, const char* function, Id type, const std::vector<Id>& args,
                         const Moments& x);

// The same for a slope computed in place, already per component of `type`.
Linear throughSlopeValue(Emitter& e, Id beta, const Moments& x, const Moments& result, Id type);

}  // namespace blc::rules
