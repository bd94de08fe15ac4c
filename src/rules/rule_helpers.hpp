// Moment arithmetic shared by the rule sets: sums of components, products of independent
// values, probabilities of booleans, and the guard that gives the original value back at zero
// variance.
#pragma once

#include "ir/module.hpp"
#include "rules/emitter.hpp"
#include "rules/linear_part.hpp"
#include "rules/rule_table.hpp"

#include <functional>
#include <map>
#include <optional>
#include <vector>

namespace blc::rules {

using ir::Id;

// The sum of a value's components (0 when it is 0).
Id sumComponents(Emitter& e, Id value);

// a . b for floats or vectors of one type; 0 when either is 0.
Id dotOf(Emitter& e, Id a, Id b);

// A float or vector times a float; 0 when either is 0.
Id timesScalar(Emitter& e, Id value, Id scalar);

// Per component of a float or vector, whether it is neither NaN nor infinite.
Id isFinite(Emitter& e, Id value);

// The moments of samples from their weighted sums about `base`: sum w (f - base),
// sum w (f - base)^2 and sum w, of `type`. The variance held to [0, the largest float] (the
// squares of samples 1e19 apart overflow, and inf - inf is NaN), the mean within the floats;
// where no sample has weight, the mean `empty` with no variance.
Moments fromSampleSums(Emitter& e, Id type, Id base, Id empty, Id sum, Id squares, Id total);

// Whether the instruction is under one of blc's own sets (blc, blc:independent, blc:linear),
// whose composite rules li20, sharing their table, leaves out as published.
bool isBlcSet(const ir::Instruction& inst, const RuleContext& context);

// Where all of `vars` are zero, the original result and no variance; elsewhere the rule's.
Moments exactAtZero(Emitter& e, Id original, const Moments& rule, const std::vector<Id>& vars);

// `value` of the original entry computed again from `seeds` (values it is computed from, each
// mapped to the id to read for it): the instructions between copied onto their operands' new
// values, every other operand at its mean, at most 16 instructions deep. A rule that integrates
// a composite from its argument (the step or square of a fract) takes this at zero variance,
// with the argument's mean for the argument: there the same as the inner instructions' means,
// bitwise, without reading their moments, which are then removed where nothing else reads them.
Id recomputedFrom(Emitter& e, const Values& values, Id value, const std::map<Id, Id>& seeds);

// The Bhatia–Davis bound: a value that lies in [lo, hi] with mean m has a variance of at most
// (m - lo)(hi - m), whatever its distribution. `x` with its mean held within `range` (per
// component, each bounded on both sides), its variance cut down to that bound, and its linear
// part in proportion.
Moments withinRange(Emitter& e, const Moments& x, const analysis::Range& range);

// max(0, v): a variance computed with a covariance can round below 0 (0 stays 0).
Id nonNegative(Emitter& e, Id v);

// A variance held to the largest float, where the true one is beyond it (a sum of two near it,
// a steep slope times a huge variance) and an infinite one would turn the closed forms
// downstream into NaN; a NaN variance becomes the largest float too (0 stays 0).
Id heldToFloats(Emitter& e, Id var);

// Var(a - b) = Va + Vb - 2 Cov(a, b), held at 0 or above.
Id differenceVariance(Emitter& e, const Moments& a, const Moments& b);

// a - b with that variance and the difference of the linear parts.
Moments difference(Emitter& e, const Moments& a, const Moments& b);

// Var(a b) of independent operands, and of a * a for the same operand.
Id productVariance(Emitter& e, const Moments& a, const Moments& b, bool same);

// A probability for a bool: its mean when it varies, else 1 or 0.
Id probability(Emitter& e, const Moments& b, Id boolType);

// The moments of a Bernoulli variable of probability p.
Moments bernoulli(Emitter& e, Id p);

// Arguments of an extended instruction start after the set and the instruction number.
inline Id argument(const ir::Instruction& inst, std::size_t i) { return inst.operandWord(2 + i); }

// The Dorn et al. rule for operations without one of their own: the square of the mean of the
// varying float operands' standard deviations (0 when none varies or the result is no float).
Id meanDeviationVariance(Emitter& e, Id resultType, const std::vector<Moments>& operands);

// mod(x, y) = y fract(x / y) for a deterministic y, with `fractFunction` the runtime's moments of
// fract; nothing for a varying y.
std::optional<Moments> moduloByFract(Emitter& e, const ir::Instruction& inst,
                                     const std::vector<Moments>& operands, RuleContext& context,
                                     const char* fractFunction);
// clamp(x, lo, hi) and smoothstep(e0, e1, x) for deterministic bounds, by the runtime's
// `function` (arguments m, v, lo, hi and e0, e1, m, v); nothing for varying bounds.
std::optional<Moments> clampBy(Emitter& e, const ir::Instruction& inst,
                               const std::vector<Moments>& operands, RuleContext& context,
                               const char* function);
std::optional<Moments> smoothstepBy(Emitter& e, const ir::Instruction& inst,
                                    const std::vector<Moments>& operands, RuleContext& context,
                                    const char* function);

// M x or x M for a deterministic matrix M: the instruction kept for the mean, and for the
// "variance" the same product of the matrix with each column c replaced by column(c) and the
// vector's vectorPart(x). Nothing for a varying matrix.
std::optional<Moments> linearMap(Emitter& e, const ir::Instruction& inst,
                                 const std::vector<Moments>& operands, RuleContext& context,
                                 const std::function<Id(Id)>& column,
                                 const std::function<Id(const Moments&)>& vectorPart);

// pow(x, q) for a deterministic q by the box kernel of Yang & Barnes; for a base bounded above,
// the runtime's `bounded`(m, v, q, a, b) on its range (Rule #1), when given. Nothing for a
// varying q.
std::optional<Moments> powerBy(Emitter& e, const ir::Instruction& inst,
                               const std::vector<Moments>& operands, RuleContext& context,
                               const char* bounded);

template <const char* kBounded>
std::optional<Moments> power(Emitter& e, const ir::Instruction& inst,
                             const std::vector<Moments>& operands, RuleContext& context) {
    return powerBy(e, inst, operands, context, kBounded);
}

// Of a float comparison: whether it asks a < b or a <= b (else a > b or a >= b), and whether
// it is strict (< or >).
bool comparesLess(spv::Op op);
bool comparesStrictly(spv::Op op);

// A comparison of operands a and b as a probability: P(a - b > 0) or the like for the difference
// of normals, whose standard deviation is `spread` (and variance `variance`, for the linear part
// through the density of the difference at 0 where the operands have linear parts).
Moments orderingProbability(Emitter& e, const ir::Instruction& inst,
                            const std::vector<Moments>& operands, Id spread, Id variance = 0);

// f(m, v) of the runtime function kFunction, per component, for an instruction of one argument.
// With a linear part through the slope of the same name (see throughSlope).
template <const char* kFunction>
std::optional<Moments> unary(Emitter& e, const ir::Instruction& inst,
                             const std::vector<Moments>& operands, RuleContext&) {
    const std::vector<Id> args = {operands[0].mean, operands[0].var};
    return momentsWithSlope(e, kFunction, inst.type, args, operands[0]);
}

template <const char* kFract>
std::optional<Moments> modulo(Emitter& e, const ir::Instruction& inst,
                              const std::vector<Moments>& operands, RuleContext& context) {
    return moduloByFract(e, inst, operands, context, kFract);
}

template <const char* kFunction>
std::optional<Moments> clamp(Emitter& e, const ir::Instruction& inst,
                             const std::vector<Moments>& operands, RuleContext& context) {
    return clampBy(e, inst, operands, context, kFunction);
}

template <const char* kFunction>
std::optional<Moments> smoothstep(Emitter& e, const ir::Instruction& inst,
                                  const std::vector<Moments>& operands, RuleContext& context) {
    return smoothstepBy(e, inst, operands, context, kFunction);
}

// For a function of one argument whose range has a finite end: the runtime's
// kClamped(m, v, a, b) on the range [a, b] (Li et al.'s renormalised box); otherwise
// kWhole(m, v), the Gaussian on the whole line.
std::optional<Moments> onRange(Emitter& e, const ir::Instruction& inst,
                               const std::vector<Moments>& operands, const RuleContext& context,
                               const char* clamped, const char* whole);

template <const char* kClamped, const char* kWhole>
std::optional<Moments> clampedDomain(Emitter& e, const ir::Instruction& inst,
                                     const std::vector<Moments>& operands, RuleContext& context) {
    return onRange(e, inst, operands, context, kClamped, kWhole);
}

}  // namespace blc::rules
