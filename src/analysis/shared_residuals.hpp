// Values whose residual reaches two operands of one later instruction. A nonlinear rule leaves
// part of its result's variance unexplained by the smoothed inputs (the residual), and the
// transform takes each residual as independent of every other value's. Where affine
// instructions carry one scalar's residual into both operands of a quotient, product or sum (a
// weighted mean's sum of weights and sum of weighted colours), that is wrong in the mean, not
// only in the variance. The band-limited code gives such a value a standard normal of its own,
// beside the inputs', so that its residual enters the covariances (docs/correlation.md,
// "Shared residuals").
#pragma once

#include "analysis/function_facts.hpp"
#include "ir/module.hpp"

#include <unordered_map>
#include <unordered_set>

namespace blc::analysis {

// The scalar float results of nonlinear instructions whose residual reaches two different
// operands of one instruction (or one operand read twice, but by a square or a vector's
// constructor), each to the number of its residual's normal: first those that reach them through
// affine instructions only, then those that reach them through smooth ones too (sin, sqrt,
// products, normalize: not abs, min, floor or step), each kind by the instructions they are
// shared at (earlier ones first where they tie), the `most` of them numbered in the order of the
// body. Values that add the same residual (x y and fma(x, y, c) for a deterministic c) share one
// normal. Which GLSL.std.450 functions are affine or smooth, `facts` says.
std::unordered_map<ir::Id, unsigned> sharedResiduals(const ir::Module& module,
                                                     const ir::Function& function,
                                                     const std::unordered_set<ir::Id>& varying,
                                                     unsigned most, FunctionFactsOf facts);

}  // namespace blc::analysis
