// The blc rule set: the most accurate rule known for each instruction (docs/rules.md §1, §2, §6).
// Under "blc" the operands carry their linear parts (Moments::linear), and products, sums,
// comparisons, max and min, select and mix use their covariance; every rule gives its result's
// linear part (docs/correlation.md). Under "blc:independent" and li20, which share this table,
// the parts are empty and the same code takes the operands as independent; an operand used
// twice (x * x) is recognised either way. Rules whose formula is not exactly the original at zero
// variance select the original there, so a shader given zero variance computes what it computed
// before.
#include "rules/blc_handlers.hpp"
#include "rules/core_instructions.hpp"
#include "rules/glsl_functions.hpp"
#include "rules/integer_rules.hpp"
#include "rules/rule_helpers.hpp"
#include "rules/rule_sets.hpp"
#include "rules/runtime_names.hpp"

#include "ir/binary.hpp"
#include "ir/glsl_std_450_names.hpp"

#include <spirv-tools/libspirv.hpp>

#include <functional>
#include <map>
#include <numbers>

namespace blc::rules {
namespace {

using ir::Id;
using spv::Op;
using Result = std::optional<Moments>;
using Operands = std::vector<Moments>;

// ---- core arithmetic ------------------------------------------------------------------------

Result negate(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    e.keep(inst);
    return Moments{inst.result, ops[0].var, eachCoefficient(ops[0].linear, [&](Id g) {
                       return e.op(Op::OpFNegate, inst.type, {g});
                   })};
}

// Var(a +- b) = Va + Vb +- 2 Cov(a, b); a + a is 2a, a - a exactly 0.
Result addOrSubtract(Emitter& e, const ir::Instruction& inst, const Operands& ops,
                     RuleContext& context) {
    e.keep(inst);
    const Moments& a = ops[0];
    const Moments& b = ops[1];
    const bool subtract = inst.opcode == Op::OpFSub;
    if (context.correlated && inst.operandWord(0) == inst.operandWord(1)) {
        if (subtract) return Moments{inst.result, 0};
        return Moments{inst.result, e.scale(a.var, 4.0F), plus(e, a.linear, a.linear)};
    }
    const Id twice = e.scale(covariance(e, a, b), 2.0F);
    Id var = e.add(a.var, b.var);
    if (twice != 0) var = nonNegative(e, subtract ? e.sub(var, twice) : e.add(var, twice));
    return Moments{inst.result, var,
                   subtract ? minus(e, a.linear, b.linear) : plus(e, a.linear, b.linear)};
}

// a b of one type for jointly Gaussian operands (Isserlis), given the product of the means:
// E = ma mb + C, Var = ma^2 Vb + mb^2 Va + Va Vb + 2 ma mb C + C^2, g = mb ga + ma gb.
Moments product(Emitter& e, Id meanProduct, const Moments& a, const Moments& b) {
    const Id c = covariance(e, a, b);
    Id var = productVariance(e, a, b, false);
    if (c != 0) {  // held within the floats as productVariance is (4 m^2 v of x * x at 1e19)
        const Id type = e.typeOf(var);
        var = e.ext(GLSLstd450NMin, type,
                    {nonNegative(e, e.add(var, e.add(e.scale(e.mul(e.mul(a.mean, b.mean), c), 2.0F),
                                                     e.square(c)))),
                     e.constant(type, 3.4e38F)});
    }
    return {e.add(meanProduct, c), var, combine(e, b.mean, a.linear, a.mean, b.linear)};
}

// x = a fract(t s) + b for a scalar x, through affine instructions with deterministic
// coefficients (a, b and s emitted from the entry's own deterministic values); t is the original
// id of fract's argument (of mod's first operand: mod(t, c) = c fract(t / c)), or of a vector
// whose `component` fract takes.
constexpr unsigned kWhole = ~0U;  // a scalar itself, not a component of a vector

struct AffineOfFract {
    Id t = 0;
    unsigned component = kWhole;
    Id a = 0;
    Id b = 0;      // 0: exactly zero
    Id scale = 0;  // s; 0: 1
};

// The same fract with other coefficients.
AffineOfFract withCoefficients(const AffineOfFract& x, Id a, Id b) {
    AffineOfFract r = x;
    r.a = a;
    r.b = b;
    return r;
}

// Of x itself, or of its `component` where x is a float vector: through vector arithmetic,
// composites and extracts too (length(fract(p) - 0.5) builds its vector so).
std::optional<AffineOfFract> affineOfFract(Emitter& e, const Values& values, Id x,
                                           unsigned component = kWhole, unsigned depth = 0) {
    const ir::Instruction* def = values.definition(x);
    const bool whole = component == kWhole;
    if (def == nullptr || depth > 8) return std::nullopt;
    if (whole ? def->type != e.floatType() : e.componentType(def->type) != e.floatType())
        return std::nullopt;
    auto varying = [&](Id id) { return values.moments(id).varying(); };
    auto inner = [&](Id id, unsigned c) { return affineOfFract(e, values, id, c, depth + 1); };
    // The same component of a deterministic operand of the same type.
    auto part = [&](Id id) { return whole ? id : e.extract(id, component); };
    std::optional<AffineOfFract> r;
    if (def->opcode == Op::OpCompositeExtract && whole && def->operands.size() == 2)
        return inner(def->operandWord(0), def->operandWord(1));
    if (def->opcode == Op::OpCompositeConstruct && !whole) {
        unsigned first = 0;
        for (const ir::Word& w : def->operands) {
            const unsigned n = e.components(e.typeOf(w.value));
            if (component < first + n) return inner(w.value, n == 1 ? kWhole : component - first);
            first += n;
        }
        return std::nullopt;
    }
    if (def->opcode == Op::OpCompositeInsert && !whole && def->operands.size() == 3) {
        const Id object = def->operandWord(0);
        if (def->operandWord(2) != component) return inner(def->operandWord(1), component);
        return e.components(e.typeOf(object)) == 1 ? inner(object, kWhole) : std::nullopt;
    }
    if (def->opcode == Op::OpVectorShuffle && !whole) {
        const unsigned n = e.components(e.typeOf(def->operandWord(0)));
        const unsigned index = def->operandWord(2 + component);
        if (index == 0xFFFFFFFFU) return std::nullopt;  // an undefined component
        return index < n ? inner(def->operandWord(0), index)
                         : inner(def->operandWord(1), index - n);
    }
    if (def->opcode == Op::OpExtInst && def->operandWord(1) == GLSLstd450Fract)
        return AffineOfFract{argument(*def, 0), component, e.constant(e.floatType(), 1.0F), 0};
    if (def->opcode == Op::OpFMod && !varying(def->operandWord(1)) &&
        varying(def->operandWord(0))) {
        const Id c = part(def->operandWord(1));
        return AffineOfFract{def->operandWord(0), component, c, 0,
                             e.op(Op::OpFDiv, e.floatType(), {e.constant(e.floatType(), 1.0F), c})};
    }
    if (def->opcode == Op::OpExtInst && def->operandWord(1) == GLSLstd450Fma) {
        const Id p = argument(*def, 0);
        const Id q = argument(*def, 1);
        const Id c = argument(*def, 2);
        if (varying(c) || varying(p) == varying(q)) return std::nullopt;
        const Id factor = part(varying(p) ? q : p);
        if ((r = inner(varying(p) ? p : q, component)))
            return withCoefficients(*r, e.mul(r->a, factor), e.add(e.mul(r->b, factor), part(c)));
        return std::nullopt;
    }
    if (def->opcode == Op::OpFNegate) {
        if ((r = inner(def->operandWord(0), component)))
            return withCoefficients(*r, e.op(Op::OpFNegate, e.floatType(), {r->a}), e.sub(0, r->b));
        return std::nullopt;
    }
    if (def->opcode == Op::OpVectorTimesScalar) {  // v s: s scales every component
        const Id s = def->operandWord(1);
        if (varying(s) || !(r = inner(def->operandWord(0), component))) return std::nullopt;
        return withCoefficients(*r, e.mul(r->a, s), e.mul(r->b, s));
    }
    const bool binary =
        def->opcode == Op::OpFAdd || def->opcode == Op::OpFSub || def->opcode == Op::OpFMul;
    if (!binary) return std::nullopt;
    const Id p = def->operandWord(0);
    const Id q = def->operandWord(1);
    if (varying(p) == varying(q)) return std::nullopt;
    const bool first = varying(p);
    const Id c = part(first ? q : p);
    if (!(r = inner(first ? p : q, component))) return std::nullopt;
    switch (def->opcode) {
        case Op::OpFAdd: return withCoefficients(*r, r->a, e.add(r->b, c));
        case Op::OpFMul: return withCoefficients(*r, e.mul(r->a, c), e.mul(r->b, c));
        default:  // OpFSub: x - c, or c - x
            if (first) return withCoefficients(*r, r->a, e.sub(r->b, c));
            return withCoefficients(*r, e.op(Op::OpFNegate, e.floatType(), {r->a}), e.sub(c, r->b));
    }
}

// Whether blc's fract of a value of this range takes the renormalised box on it (docs/rules.md
// §6): a range with a finite end, at most 16 periods wide if both are finite. Wider, the box
// matters little (the runtime takes it for boxes up to 8 periods wide), and a hash's
// fract(sin(x) * 43758.5) would carry both paths for nothing, a kernel twice the size for
// lavapipe to compile.
bool fractOnRange(const analysis::Interval& range) {
    if (range.empty() || (!std::isfinite(range.lo) && !std::isfinite(range.hi))) return false;
    const double width = range.hi - range.lo;
    return !std::isfinite(width) || width <= 16.0;
}

// An affine function of fract whose square or absolute value may be integrated against the
// argument's Gaussian: not where blc's fract of that argument takes the box on its range, which
// the integral would contradict (the iterates of q = fract(1.7 q + 0.13) are uniform, not
// Gaussian).
std::optional<AffineOfFract> integrableFract(Emitter& e, const Values& values, Id x,
                                             unsigned component = kWhole) {
    std::optional<AffineOfFract> affine = affineOfFract(e, values, x, component);
    // (mod's rule takes fract's on the whole line, whatever the range)
    if (affine && affine->scale == 0 && fractOnRange(values.range(affine->t))) return std::nullopt;
    return affine;
}

// One component of a value's moments (all of it for kWhole).
Moments componentOf(Emitter& e, const Moments& x, unsigned component) {
    if (component == kWhole) return x;
    return {e.extract(x.mean, component), x.var == 0 ? 0 : e.extract(x.var, component),
            eachCoefficient(x.linear, [&](Id g) { return e.extract(g, component); })};
}

// The moments of f(a fract(t s) + b) by the runtime's `function`(m, v, a, b) of the moments of
// t s, through its slope in t s.
Moments ofFract(Emitter& e, const Values& values, const AffineOfFract& affine, bool correlated,
                const char* function) {
    Moments t = componentOf(e, values.moments(affine.t), affine.component);
    if (!correlated) t.linear.clear();
    if (affine.scale != 0)
        t = {e.mul(t.mean, affine.scale), e.mul(t.var, e.square(affine.scale)),
             scaled(e, t.linear, affine.scale)};
    const std::vector<Id> args = {t.mean, e.materialize(t.var, e.floatType()), affine.a,
                                  e.materialize(affine.b, e.floatType())};
    return momentsWithSlope(e, function, e.floatType(), args, t);
}

// (a fract(t) + b)^2 integrated exactly against t's Gaussian over the periods
// (blc_square_of_fract_moments), where the product rule would take the operand for a Gaussian,
// which a fract that wraps is far from (the circles' grid lines).
Moments squareOfFractMoments(Emitter& e, const Values& values, const AffineOfFract& affine,
                             bool correlated) {
    return ofFract(e, values, affine, correlated, "blc_square_of_fract_moments");
}

// `inst` (its operands the means) with its operand x computed again from `seeds`
// (recomputedFrom): a composite's value at zero variance, which reads none of the moments of the
// instructions between (x's, fract's).
Id atArgumentMean(Emitter& e, const ir::Instruction& inst, Id x, const Values& values,
                  const std::map<Id, Id>& seeds) {
    ir::Instruction copy = inst;
    const Id mean = values.moments(x).mean;
    const Id again = recomputedFrom(e, values, x, seeds);
    for (ir::Word& w : copy.operands)
        if (w.isId && w.value == mean) w.value = again;
    const Id result = e.op(copy.opcode, copy.type, copy.operands);
    e.decorations().copy(inst.result, result);
    return result;
}

// x * x (+ c for fma) for x = a fract(t) + b, by squareOfFractMoments. blc only: li20 composes
// as published.
std::optional<Moments> squareOfFract(Emitter& e, const ir::Instruction& inst, Id addend,
                                     const RuleContext& context) {
    if (!isBlcSet(inst, context)) return std::nullopt;
    const ir::Instruction* source = context.values->definition(inst.result);
    if (source == nullptr) return std::nullopt;
    const Id x = inst.opcode == Op::OpExtInst ? argument(*source, 0) : source->operandWord(0);
    const std::optional<AffineOfFract> affine = integrableFract(e, *context.values, x);
    if (!affine) return std::nullopt;
    Moments rule = squareOfFractMoments(e, *context.values, *affine, context.correlated);
    rule.mean = e.add(rule.mean, addend);
    const Moments t = context.values->moments(affine->t);
    return exactAtZero(e, atArgumentMean(e, inst, x, *context.values, {{affine->t, t.mean}}), rule,
                       {componentOf(e, t, affine->component).var});
}

// X^2 (+ c, already in `original`): E = original + v, Var = 4 m^2 v + 2 v^2, g = 2 m g. At
// v = 0 exactly the original and 0, where 4 m^2 v would be inf * 0 for an m whose square
// overflows (exp(-x * x) at x = 1e30 is then 0, as in the original, not a NaN's 3.4e38).
Moments square(Emitter& e, Id original, const Moments& x) {
    const Moments rule{e.add(original, x.var), productVariance(e, x, x, true),
                       scaled(e, x.linear, e.scale(x.mean, 2.0F))};
    return exactAtZero(e, original, rule, {x.var});
}

Result multiply(Emitter& e, const ir::Instruction& inst, const Operands& ops,
                RuleContext& context) {
    e.keep(inst);
    const bool same = inst.operandWord(0) == inst.operandWord(1);
    if (same) {
        if (Result square = squareOfFract(e, inst, 0, context)) return square;
        return square(e, inst.result, ops[0]);
    }
    const Moments rule = product(e, inst.result, ops[0], ops[1]);
    // Of two values within [0, 1] (steps, masks, weights), E[AB] lies within
    // [max(0, E A + E B - 1), min(E A, E B)] whatever their joint law, as (1 - A)(1 - B) >= 0 and
    // AB <= A, B: step(a, x) * step(x, b) is an interval's probability, which the product of
    // their linear parts misses by the rest of the bivariate normal's series.
    // (The ranges are widened by float rounding: a step's is [-1e-7, 1 + 1e-7] or so.)
    auto unit = [](const analysis::Interval& i) { return i.lo >= -1e-6 && i.hi <= 1.0 + 1e-6; };
    if (context.ranges.size() != 2 || !unit(context.ranges[0]) || !unit(context.ranges[1]) ||
        !ops[0].varying() || !ops[1].varying())
        return rule;
    const Id one = e.constant(inst.type, 1.0F);
    const Id lowest =
        e.ext(GLSLstd450FMax, inst.type,
              {e.sub(e.add(ops[0].mean, ops[1].mean), one), e.constant(inst.type, 0.0F)});
    const Id highest = e.ext(GLSLstd450FMin, inst.type, {ops[0].mean, ops[1].mean});
    const Moments held{e.ext(GLSLstd450FClamp, inst.type, {rule.mean, lowest, highest}), rule.var,
                       rule.linear};
    return exactAtZero(e, inst.result, held, {ops[0].var, ops[1].var});
}

Result divide(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext& context) {
    e.keep(inst);
    if (!ops[1].varying())
        return Moments{inst.result,
                       e.op(Op::OpFDiv, inst.type, {ops[0].var, e.square(ops[1].mean)}),
                       eachCoefficient(ops[0].linear, [&](Id g) {
                           return e.op(Op::OpFDiv, inst.type, {g, ops[1].mean});
                       })};
    // a * (1/b), with 1/b by the power rule (approximate); under blc, for a divisor bounded
    // below by a positive a, by blc_bounded_reciprocal_moments.
    const Id f = e.floatType();
    const analysis::Interval divisor =
        context.ranges.size() == 2 ? context.ranges[1] : analysis::Interval{};
    const bool bounded = isBlcSet(inst, context) && divisor.lo > 0.0;
    const char* function = bounded ? "blc_bounded_reciprocal_moments" : "blc_power_moments";
    const std::vector<Id> args = std::vector<Id>{
        ops[1].mean, ops[1].var, e.constant(f, bounded ? static_cast<float>(divisor.lo) : -1.0F)};
    Moments inverse = momentsWithSlope(e, function, inst.type, args, ops[1]);
    const Moments rule = product(e, e.mul(ops[0].mean, inverse.mean), ops[0], inverse);
    return exactAtZero(e, inst.result, rule, {ops[0].var, ops[1].var});
}

// The moments of x . x for a Gaussian x, given the dot product of its means: E = |m|^2 + sum v
// and Var = 4 m . S m + 2 tr(S^2) for its covariance S. With a linear part G (a coefficient
// vector g_j per input) and residuals r, S = G G^T + diag(r): the linear part of x . x is
// 2 m . g_j, and tr(S^2) = sum_jl (g_j . g_l)^2 + 2 sum_j (g_j g_j) . r + r . r, so components
// correlated through their linear parts count as they are (distance(p, p.yx), a rotated offset).
Moments squaredLength(Emitter& e, const Moments& x, Id meansSquared) {
    const Id mean = e.add(meansSquared, sumComponents(e, x.var));
    if (x.linear.empty())
        return {mean, e.add(dotOf(e, e.scale(e.square(x.mean), 4.0F), x.var),
                            e.scale(dotOf(e, x.var, x.var), 2.0F))};
    const Id r = residual(e, x);
    Id trace = dotOf(e, r, r);
    for (std::size_t j = 0; j < x.linear.size(); ++j) {
        const Id gj = x.linear[j];
        if (gj == 0) continue;
        trace = e.add(trace, e.scale(dotOf(e, e.mul(gj, gj), r), 2.0F));
        for (std::size_t l = 0; l <= j; ++l)
            if (x.linear[l] != 0)
                trace = e.add(trace,
                              e.scale(e.square(dotOf(e, gj, x.linear[l])), l == j ? 1.0F : 2.0F));
    }
    const Id twice = e.scale(x.mean, 2.0F);
    const Linear linear = eachCoefficient(x.linear, [&](Id g) { return dotOf(e, twice, g); });
    const Id rest = e.add(dotOf(e, e.scale(e.square(x.mean), 4.0F), r), e.scale(trace, 2.0F));
    return {mean, e.add(rest, squaredNorm(e, linear)), linear};
}

// x . x as squaredLength does, but under blc each component of x that is an affine function of
// fract squared exactly (squareOfFract's moments), where the Gaussian terms would take a wrapped
// cell coordinate for a Gaussian: length(fract(p) - 0.5) is a circle grid's distance. The
// squares' residuals are independent, their linear parts add. `x` is the original id of the
// vector, `moments` its moments, `meansSquared` the dot product of its means.
// Nothing where no component is such a fract.
std::optional<Moments> squaredLengthOfFract(Emitter& e, const ir::Instruction& inst, Id x,
                                            const Moments& moments, const RuleContext& context) {
    const unsigned n = e.components(e.typeOf(moments.mean));
    if (!isBlcSet(inst, context) || n == 1) return std::nullopt;
    std::vector<std::optional<AffineOfFract>> affine(n);
    bool any = false;
    for (unsigned i = 0; i < n; ++i)
        any = (affine[i] = integrableFract(e, *context.values, x, i)).has_value() || any;
    if (!any) return std::nullopt;
    Id mean = 0;
    Id residuals = 0;
    Linear linear;
    for (unsigned i = 0; i < n; ++i) {
        const Moments c = componentOf(e, moments, i);
        const Moments square =
            affine[i] ? squareOfFractMoments(e, *context.values, *affine[i], context.correlated)
                      : Moments{e.add(e.square(c.mean), c.var), productVariance(e, c, c, true),
                                scaled(e, c.linear, e.scale(c.mean, 2.0F))};
        mean = e.add(mean, square.mean);
        residuals = e.add(residuals, residual(e, square));
        linear = plus(e, linear, square.linear);
    }
    return Moments{mean, e.add(residuals, squaredNorm(e, linear)), linear};
}

Moments squaredLengthOf(Emitter& e, const ir::Instruction& inst, Id x, const Moments& moments,
                        Id meansSquared, const RuleContext& context) {
    const std::optional<Moments> fract = squaredLengthOfFract(e, inst, x, moments, context);
    return fract ? *fract : squaredLength(e, moments, meansSquared);
}

// The vector argument of length or normalize, in the original module.
Id argumentOf(const ir::Instruction& inst, const RuleContext& context) {
    const ir::Instruction* source =
        context.values != nullptr ? context.values->definition(inst.result) : nullptr;
    return source == nullptr ? 0 : argument(*source, 0);
}

// |x|^2 of the vector argument of length or normalize.
Moments squaredLengthOfArgument(Emitter& e, const ir::Instruction& inst, const Moments& x,
                                const RuleContext& context) {
    return squaredLengthOf(e, inst, argumentOf(inst, context), x, dotOf(e, x.mean, x.mean),
                           context);
}

// a . b of two values (not one value with itself), given the dot product of their means.
Moments dotProduct(Emitter& e, Id meanDot, const Moments& a, const Moments& b) {
    if (a.linear.empty() && b.linear.empty()) {
        const Id var =
            e.add(e.add(dotOf(e, e.square(a.mean), b.var), dotOf(e, e.square(b.mean), a.var)),
                  dotOf(e, a.var, b.var));
        return Moments{meanDot, var};
    }
    const std::size_t k = std::max(a.linear.size(), b.linear.size());
    Linear linear(k, 0);
    for (std::size_t i = 0; i < k; ++i) {
        const Id ga = coefficient(a.linear, i);
        const Id gb = coefficient(b.linear, i);
        linear[i] = e.add(dotOf(e, b.mean, ga), dotOf(e, a.mean, gb));
    }
    const Id c = covariance(e, a, b);
    const Id rest = e.add(e.add(dotOf(e, e.square(a.mean), residual(e, b)),
                                dotOf(e, e.square(b.mean), residual(e, a))),
                          e.add(dotOf(e, a.var, b.var), dotOf(e, c, c)));
    return Moments{e.add(meanDot, sumComponents(e, c)), e.add(rest, squaredNorm(e, linear)),
                   linear};
}

// a . b: the sum of the components' products. With linear parts each product by Isserlis, the
// covariances between products through their linear parts (their second-order terms left out).
Result dot(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext& context) {
    e.keep(inst);
    const Moments& a = ops[0];
    const Moments& b = ops[1];
    if (inst.operandWord(0) == inst.operandWord(1)) {
        const ir::Instruction* source =
            context.values != nullptr ? context.values->definition(inst.result) : nullptr;
        if (source == nullptr) return squaredLength(e, a, inst.result);
        // Squares of fract components are the runtime's, not the original dot at zero variance.
        return exactAtZero(
            e, inst.result,
            squaredLengthOf(e, inst, source->operandWord(0), a, inst.result, context), {a.var});
    }
    return dotProduct(e, inst.result, a, b);
}

// v s for a vector (or float) v and a float s, given the product of the means: per component
// as product(), C_j = g_vj . g_s.
Moments vectorScalarProduct(Emitter& e, Id meanProduct, const Moments& v, const Moments& s) {
    Id var = e.add(
        e.add(timesScalar(e, e.square(v.mean), s.var), timesScalar(e, v.var, e.square(s.mean))),
        timesScalar(e, v.var, s.var));
    Id c = 0;
    const std::size_t k = std::max(v.linear.size(), s.linear.size());
    Linear linear(k, 0);
    for (std::size_t i = 0; i < k; ++i) {
        const Id gv = coefficient(v.linear, i);
        const Id gs = coefficient(s.linear, i);
        c = e.add(c, timesScalar(e, gv, gs));
        linear[i] = e.add(timesScalar(e, gv, s.mean), timesScalar(e, v.mean, gs));
    }
    if (c != 0)
        var = nonNegative(
            e, e.add(var,
                     e.add(e.scale(timesScalar(e, e.mul(v.mean, c), s.mean), 2.0F), e.square(c))));
    return Moments{e.add(meanProduct, c), var, linear};
}

Result vectorTimesScalar(Emitter& e, const ir::Instruction& inst, const Operands& ops,
                         RuleContext&) {
    e.keep(inst);
    return vectorScalarProduct(e, inst.result, ops[0], ops[1]);
}

// M x and x M for a deterministic matrix: the variance goes through M with squared entries.
Result matrixVector(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext& c) {
    return linearMap(
        e, inst, ops, c, [&](Id column) { return e.square(column); },
        [](const Moments& x) { return x.var; });
}

// ---- composites: the same operation on means and on variances --------------------------------

// Operands are replaced by their variances (a zero of the operand's type where deterministic);
// bool results become probabilities.
Result composite(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    const bool boolean = e.isBoolType(inst.type);
    const Id type = boolean ? e.asFloat(inst.type) : inst.type;
    auto rebuild = [&](bool variance) {
        std::vector<ir::Word> words = inst.operands;
        std::size_t next = 0;
        for (ir::Word& w : words) {
            if (!w.isId) continue;
            const Moments& m = ops[next++];
            const Id operandType = e.typeOf(m.mean);
            if (boolean) {
                const Id p = probability(e, m, operandType);
                w.value = variance ? bernoulli(e, p).var : p;
            } else {
                w.value = variance ? e.materialize(m.var, operandType) : m.mean;
            }
        }
        return e.op(inst.opcode, type, words);
    };
    if (!boolean) {
        e.keep(inst);
        // The same instruction on each coefficient, where any operand has one.
        std::size_t k = 0;
        for (const Moments& m : ops) k = std::max(k, m.linear.size());
        Linear linear(k, 0);
        for (std::size_t i = 0; i < k; ++i) {
            bool any = false;
            for (const Moments& m : ops) any = any || (i < m.linear.size() && m.linear[i] != 0);
            if (!any) continue;
            std::vector<ir::Word> words = inst.operands;
            std::size_t next = 0;
            for (ir::Word& w : words) {
                if (!w.isId) continue;
                const Moments& m = ops[next++];
                w.value = e.materialize(coefficient(m.linear, i), e.typeOf(m.mean));
            }
            linear[i] = e.op(inst.opcode, type, words);
        }
        return Moments{inst.result, rebuild(true), linear};
    }
    return Moments{rebuild(false), rebuild(true)};
}

// P(A and B) of two events carried as probabilities: with linear parts pa pb + Cov(A, B), held
// to the bounds that any joint law of two events obeys, [max(0, pa + pb - 1), min(pa, pb)];
// otherwise the events are independent. Its linear part pb gA + pa gB.
struct Joint {
    Id pa = 0;
    Id pb = 0;
    Id both = 0;
    Linear bothLinear;
    bool correlated = false;
};
Joint joint(Emitter& e, Id boolType, const Moments& a, const Moments& b) {
    const Id type = e.asFloat(boolType);
    Joint j{probability(e, a, boolType), probability(e, b, boolType), 0, {}, false};
    j.both = e.mul(j.pa, j.pb);
    if (const Id c = covariance(e, a, b); c != 0) {
        const Id lowest =
            e.ext(GLSLstd450FMax, type,
                  {e.sub(e.add(j.pa, j.pb), e.constant(type, 1.0F)), e.constant(type, 0.0F)});
        const Id highest = e.ext(GLSLstd450FMin, type, {j.pa, j.pb});
        j.both = e.ext(GLSLstd450FClamp, type, {e.add(j.both, c), lowest, highest});
        j.correlated = true;
    }
    if (!a.linear.empty() || !b.linear.empty())
        j.bothLinear = combine(e, j.pb, a.linear, j.pa, b.linear);
    return j;
}

// a and b, and a or b, of the events joined in `j`, with their linear parts.
Moments bothOf(Emitter& e, const Joint& j) {
    Moments r = bernoulli(e, j.both);
    r.linear = j.bothLinear;
    return r;
}
Moments eitherOf(Emitter& e, const Joint& j, const Moments& a, const Moments& b) {
    Moments r = bernoulli(e, e.sub(e.add(j.pa, j.pb), j.both));
    r.linear = minus(e, plus(e, a.linear, b.linear), j.bothLinear);
    return r;
}

// The value of the bool `arm` of select(condition, ...) where the select takes it (`taken`
// says which arm: true for the first), if the condition decides it there: the arm is the
// condition or its negation. glslang's short circuits are such selects: a && b is
// select(a, b, a), a || b is select(!a, b, a), whose last arm is a where a is false (true).
std::optional<bool> armGivenCondition(const Values* values, Id condition, Id arm, bool taken) {
    if (values == nullptr) return std::nullopt;
    auto negation = [&](Id x, Id of) {
        const ir::Instruction* def = values->definition(x);
        return def != nullptr && def->opcode == Op::OpLogicalNot && def->operandWord(0) == of;
    };
    if (arm == condition) return taken;
    if (negation(arm, condition) || negation(condition, arm)) return !taken;
    return std::nullopt;
}

// select(c, a, b) of bools with one arm known where it is taken (armGivenCondition): a
// conjunction or a disjunction of c and the other arm, which the covariance of their linear
// parts joins as in `logical`. Second arm false: c && a; true: !c || a. First arm true: c || b;
// false: !c && b.
Result shortCircuit(Emitter& e, const ir::Instruction& inst, const Operands& ops,
                    const std::optional<bool>& ka, const std::optional<bool>& kb) {
    const Id type = e.asFloat(inst.type);
    const Moments& c = ops[0];
    const Moments& other = ka ? ops[2] : ops[1];
    const Joint j = joint(e, inst.type, c, other);
    const Linear negated =
        eachCoefficient(c.linear, [&](Id g) { return e.op(Op::OpFNegate, type, {g}); });
    if (kb && !*kb) return bothOf(e, j);             // P(c and a)
    if (ka && *ka) return eitherOf(e, j, c, other);  // P(c) + P(b) - P(c and b)
    Moments r;
    if (kb) {  // 1 - P(c) + P(c and a)
        r = bernoulli(e, e.add(e.sub(e.constant(type, 1.0F), j.pa), j.both));
        r.linear = plus(e, negated, j.bothLinear);
    } else {  // P(b) - P(c and b)
        r = bernoulli(e, e.sub(j.pb, j.both));
        r.linear = minus(e, other.linear, j.bothLinear);
    }
    return r;
}

// select(c, a, b): per component, with a varying condition, the mixture of a and b.
Result select(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext& context) {
    const Moments& c = ops[0];
    const Moments& a = ops[1];
    const Moments& b = ops[2];
    if (e.isBoolType(inst.type)) {  // of probabilities: P(c) P(a | c) + (1 - P(c)) P(b | not c)
        const Id type = e.asFloat(inst.type);
        const ir::Instruction* original =
            context.values != nullptr ? context.values->definition(inst.result) : nullptr;
        auto known = [&](std::size_t operand) {
            return original == nullptr
                       ? std::nullopt
                       : armGivenCondition(context.values, original->operandWord(0),
                                           original->operandWord(operand), operand == 1);
        };
        const std::optional<bool> ka = known(1);
        const std::optional<bool> kb = known(2);
        if (c.varying() && ka.has_value() != kb.has_value())
            return shortCircuit(e, inst, ops, ka, kb);
        auto p = [&](const Moments& arm, const std::optional<bool>& k) {
            return k ? e.constant(type, *k ? 1.0F : 0.0F) : probability(e, arm, inst.type);
        };
        const Id pa = p(a, ka);
        const Id pb = p(b, kb);
        if (!c.varying()) return bernoulli(e, e.op(Op::OpSelect, type, {c.mean, pa, pb}));
        return bernoulli(e, e.ext(GLSLstd450FMix, type, {pb, pa, c.mean}));
    }
    const std::size_t k = std::max(a.linear.size(), b.linear.size());
    if (!c.varying()) {
        e.keep(inst);
        Linear linear(k, 0);
        for (std::size_t i = 0; i < k; ++i) {
            const Id ga = coefficient(a.linear, i);
            const Id gb = coefficient(b.linear, i);
            if (ga != 0 || gb != 0)
                linear[i] =
                    e.op(Op::OpSelect, inst.type,
                         {c.mean, e.materialize(ga, inst.type), e.materialize(gb, inst.type)});
        }
        return Moments{
            inst.result,
            e.op(Op::OpSelect, inst.type,
                 {c.mean, e.materialize(a.var, inst.type), e.materialize(b.var, inst.type)}),
            linear};
    }
    Moments r = e.callPerComponent(
        "blc_mixture", inst.type,
        {c.mean, a.mean, e.materialize(a.var, inst.type), b.mean, e.materialize(b.var, inst.type)});
    if (c.linear.empty() && k == 0) return r;
    // b + c (a - b) with c's linear part: E gains Cov(c, a - b), and
    // g = p ga + (1 - p) gb + (ma - mb) gc. The variance gains, to first order in the
    // covariances, 2 (ma - mb) Cov(c, (1 - p) a + p b) - Cov(c, a - b)^2 (docs/correlation.md,
    // "Two-operand rules with the covariance"): exact for select(x < 0.7, 2 + 2x, -1 + 2x).
    const Linear difference = minus(e, a.linear, b.linear);
    const Id shift = covariance(e, c, Moments{0, 0, difference});
    r.mean = e.add(r.mean, shift);
    const Id rest = e.sub(e.constant(inst.type, 1.0F), c.mean);
    const Id gap = e.sub(a.mean, b.mean);
    const Id between =
        covariance(e, c, Moments{0, 0, combine(e, rest, a.linear, c.mean, b.linear)});
    if (between != 0) {
        const Id gained = e.add(r.var, e.mul(e.scale(gap, 2.0F), between));
        r.var = nonNegative(e, shift == 0 ? gained : e.sub(gained, e.square(shift)));
    }
    r.linear = plus(e, combine(e, c.mean, a.linear, rest, b.linear), scaled(e, c.linear, gap));
    return r;
}

// |u| against a deterministic c: the normal mass of u between -c and c (or beyond), where the
// comparison of |u|'s own moments took the folded normal for a normal (P(|x - 0.6| < 0.1) at
// x ~ N(0.6, 0.04) came out 0.31 for 0.38). `absolute` is the operand that is abs(u).
Moments absoluteComparison(Emitter& e, const ir::Instruction& inst, const Moments& u, Id c,
                           std::size_t absolute) {
    const bool less = comparesLess(inst.opcode);
    const bool strict = comparesStrictly(inst.opcode);
    // |u| < c and c > |u| are inside; the others the complement of inside, its strictness
    // the other way round.
    const bool inside = less == (absolute == 0);
    const Id type = e.asFloat(inst.type);
    const Id s = e.ext(GLSLstd450Sqrt, type, {e.materialize(u.var, type)});
    const Moments in = e.callPerComponent("blc_inside_moments", type,
                                          {u.mean, s, c, e.constantBool(inside == strict)});
    const Id beta = e.callEach("blc_inside_slope", type, {u.mean, s, c});
    if (inside) return {in.mean, in.var, throughSlopeValue(e, beta, u, in, type)};
    const Id negated = e.op(Op::OpFNegate, type, {beta});
    const Moments out{e.sub(e.constant(type, 1.0F), in.mean), in.var};
    return {out.mean, out.var, throughSlopeValue(e, negated, u, out, type)};
}

// `value` (of id `id`) against a deterministic c by `inst`'s comparison, `value` its first
// operand if `left`: for abs(u) u's mass within or beyond c; for max(a, b) and min(a, b) the
// 'and' or the 'or' of a's and b's comparisons with c (max(a, b) < c is a < c and b < c),
// joined by their linear parts' covariance (`joint`): a box test max(abs(x), abs(y)) < w is
// the product of two bands. Otherwise the normal probability of the difference.
Moments comparisonWith(Emitter& e, const ir::Instruction& inst, const Values& values, Id id,
                       const Moments& value, Id c, bool left, unsigned depth) {
    const ir::Instruction* def = values.definition(id);
    const std::uint32_t op =
        def != nullptr && def->opcode == Op::OpExtInst ? def->operandWord(1) : 0;
    if (op == GLSLstd450FAbs)
        return absoluteComparison(e, inst, values.moments(def->operandWord(2)), c, left ? 0 : 1);
    const bool maximum = op == GLSLstd450FMax || op == GLSLstd450NMax;
    if ((maximum || op == GLSLstd450FMin || op == GLSLstd450NMin) && depth < 4) {
        auto side = [&](Id x) {
            return comparisonWith(e, inst, values, x, values.moments(x), c, left, depth + 1);
        };
        const Moments a = side(def->operandWord(2));
        const Moments b = side(def->operandWord(3));
        const Joint j = joint(e, inst.type, a, b);
        // max below c, min above it: both
        return maximum == (comparesLess(inst.opcode) == left) ? bothOf(e, j) : eitherOf(e, j, a, b);
    }
    const Moments constant{c, 0};
    const Id spread = e.ext(GLSLstd450Sqrt, e.asFloat(inst.type),
                            {e.materialize(value.var, e.asFloat(inst.type))});
    return orderingProbability(
        e, inst, left ? Operands{value, constant} : Operands{constant, value}, spread, value.var);
}

Result compare(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext& context) {
    const ir::Instruction* original =
        context.values != nullptr ? context.values->definition(inst.result) : nullptr;
    for (std::size_t k = 0; original != nullptr && k < 2; ++k)
        if (ops[k].varying() && !ops[1 - k].varying())
            return comparisonWith(e, inst, *context.values, original->operandWord(k), ops[k],
                                  ops[1 - k].mean, k == 0, 0);
    const Id var = differenceVariance(e, ops[0], ops[1]);
    const Id spread = e.ext(GLSLstd450Sqrt, e.asFloat(inst.type), {var});
    return orderingProbability(e, inst, ops, spread, var);
}

// Not, and, or, equal and not equal of events, from their joint probability (`joint`).
Result logical(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    const Id type = e.asFloat(inst.type);
    const Id one = e.constant(type, 1.0F);
    const Moments& a = ops[0];
    if (inst.opcode == Op::OpLogicalNot) {
        Moments r = bernoulli(e, e.sub(one, probability(e, a, inst.type)));
        r.linear = eachCoefficient(a.linear, [&](Id g) { return e.op(Op::OpFNegate, type, {g}); });
        return r;
    }
    const Moments& b = ops[1];
    const Joint j = joint(e, inst.type, a, b);
    const Id pa = j.pa;
    const Id pb = j.pb;
    const Id both = j.both;
    const Linear& bothLinear = j.bothLinear;
    if (inst.opcode == Op::OpLogicalAnd) return bothOf(e, j);
    if (inst.opcode == Op::OpLogicalOr) return eitherOf(e, j, a, b);
    const Linear sum = plus(e, a.linear, b.linear);
    // Equal: both or neither, 1 - pa - pb + 2 P(A and B).
    const Id equal = e.add(both, e.mul(e.sub(one, pa), e.sub(one, pb)));
    const Id p = j.correlated ? e.add(equal, e.sub(both, e.mul(pa, pb))) : equal;
    Moments r = bernoulli(e, inst.opcode == Op::OpLogicalEqual ? p : e.sub(one, p));
    Linear linear = minus(e, scaled(e, bothLinear, e.constant(type, 2.0F)), sum);
    if (inst.opcode != Op::OpLogicalEqual)
        linear = eachCoefficient(linear, [&](Id g) { return e.op(Op::OpFNegate, type, {g}); });
    r.linear = bothLinear.empty() && sum.empty() ? Linear{} : linear;
    return r;
}

// a == b of a varying difference of normals has probability 0 (a != b: 1), the comparison
// itself where nothing varies.
Result equality(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    e.keep(inst);
    const Id type = e.asFloat(inst.type);
    const bool equal = inst.opcode == Op::OpFOrdEqual || inst.opcode == Op::OpFUnordEqual;
    const Id original =
        e.op(Op::OpSelect, type, {inst.result, e.constant(type, 1.0F), e.constant(type, 0.0F)});
    const Moments rule{e.constant(type, equal ? 0.0F : 1.0F), 0};
    return exactAtZero(e, original, rule, {ops[0].var, ops[1].var});
}

// ---- GLSL.std.450 ---------------------------------------------------------------------------

// a b + c: the product as multiply's, then the sum with Cov(a b, c) through the linear parts.
Result fma(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext& context) {
    e.keep(inst);
    const bool same = argument(inst, 0) == argument(inst, 1);
    std::optional<Moments> ofFract;
    if (same) ofFract = squareOfFract(e, inst, ops[2].mean, context);  // a a + c
    const Moments ab = ofFract ? *ofFract
                       : same  ? square(e, inst.result, ops[0])
                               : product(e, inst.result, ops[0], ops[1]);
    const Id twice = e.scale(covariance(e, ab, ops[2]), 2.0F);
    Id var = e.add(ab.var, ops[2].var);
    if (twice != 0) var = nonNegative(e, e.add(var, twice));
    return Moments{ab.mean, var, plus(e, ab.linear, ops[2].linear)};
}

// A value as deterministic factors times a core: through negation and products and quotients
// by deterministic values (-x, c * x, x / c). The factors are the original's ids, emitted only
// once a caller has matched the whole expression.
struct Factored {
    Id core = 0;
    std::vector<std::pair<const ir::Instruction*, bool>> factors;  // (definition, divides)
};
Factored factored(const Values& values, Id x) {
    Factored f;
    for (;;) {
        const ir::Instruction* d = values.definition(x);
        if (d == nullptr) break;
        if (d->opcode == Op::OpFNegate) {
            f.factors.emplace_back(d, false);
            x = d->operandWord(0);
            continue;
        }
        if (d->opcode != Op::OpFMul && d->opcode != Op::OpVectorTimesScalar &&
            d->opcode != Op::OpFDiv)
            break;
        const bool aVaries = values.moments(d->operandWord(0)).varying();
        const bool bVaries = values.moments(d->operandWord(1)).varying();
        if (aVaries == bVaries || (!aVaries && d->opcode != Op::OpFMul)) break;
        f.factors.emplace_back(d, d->opcode == Op::OpFDiv);
        x = d->operandWord(aVaries ? 0 : 1);
    }
    f.core = x;
    return f;
}

// The product of the factors, as values of `type`: -1 for a negation, the deterministic
// operand (splatted for a vector times a scalar) or its reciprocal for a quotient.
Id factorProduct(Emitter& e, const Values& values, const Factored& f, Id type) {
    Id product = 0;
    for (const auto& [d, divides] : f.factors) {
        Id factor = e.constant(type, -1.0F);
        if (d->opcode != Op::OpFNegate) {
            const bool first = !values.moments(d->operandWord(0)).varying();
            factor = values.moments(d->operandWord(first ? 0 : 1)).mean;
            if (d->opcode == Op::OpVectorTimesScalar)
                factor = e.construct(type, std::vector<Id>(e.components(type), factor));
            if (divides) factor = e.op(Op::OpFDiv, type, {e.constant(type, 1.0F), factor});
        }
        product = product == 0 ? factor : e.mul(product, factor);
    }
    return product;
}

// exp(k x^2) for a deterministic k, written as exp(-x * x), exp(-2.0 * x * x) or
// exp(-(x * x) / s): exactly, by the Gaussian integral E[e^(c X^2)] = e^(c m^2 / (1 - 2 c v)) /
// sqrt(1 - 2 c v) (docs/rules.md §6). Composing the product's moments with exp's rule takes
// k x^2 for a truncated Gaussian (at m = 18.3, v = 100: 0.0020 for 0.0133), or, where the range
// analysis does not see the sign of (c x) x, for a Gaussian on the whole line (exp(-2 x x) at
// m = -2.7, v = 1/4: 0.78 for 0.00048). blc only; li20 composes as published.
std::optional<Moments> expOfSquare(Emitter& e, const ir::Instruction& inst, RuleContext& context) {
    if (!isBlcSet(inst, context)) return std::nullopt;
    const ir::Instruction* original = context.values->definition(inst.result);
    if (original == nullptr) return std::nullopt;
    const Values& values = *context.values;
    const Id type = inst.type;
    const Factored outer = factored(values, argument(*original, 0));
    const ir::Instruction* product = values.definition(outer.core);
    if (product == nullptr || product->opcode != Op::OpFMul) return std::nullopt;
    const Factored a = factored(values, product->operandWord(0));
    const Factored b = factored(values, product->operandWord(1));
    if (a.core != b.core) return std::nullopt;
    Id k = 0;
    for (const Factored* f : {&outer, &a, &b})
        if (const Id factor = factorProduct(e, values, *f, type); factor != 0)
            k = k == 0 ? factor : e.mul(k, factor);
    if (k == 0) k = e.constant(type, 1.0F);
    Moments x = values.moments(a.core);
    if (!context.correlated) x.linear.clear();
    e.keep(inst);
    const Moments rule = momentsWithSlope(e, "blc_exp_square_moments", type,
                                          {x.mean, e.materialize(x.var, type), k}, x);
    return exactAtZero(e, inst.result, rule, {x.var});
}

Result exponential(Emitter& e, const ir::Instruction& inst, const Operands& ops,
                   RuleContext& context) {
    if (Result square = expOfSquare(e, inst, context)) return square;
    return clampedDomain<kGaussianExp, kExp>(e, inst, ops, context);
}

// fract of a value whose range has a finite end: Rule #1's renormalised box on that range, where
// a bound is near enough to matter (an iterated fract(a fract(x) + b)); blc only, li20 composes
// as published.
Result fract(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext& context) {
    const analysis::Interval range =
        context.ranges.empty() ? analysis::Interval{} : context.ranges[0];
    if (!isBlcSet(inst, context) || !fractOnRange(range))
        return unary<kFract>(e, inst, ops, context);
    return onRange(e, inst, ops, context, kBoundedFract, kFract);
}

// mod(x, y) for a deterministic y: for an integer-valued x (a floor, a sum of floors), over the
// integers near its mean, each weighted by the normal mass within 1/2 of it; otherwise
// y fract(x / y). A Gaussian across the jumps of mod at the integers would put half its mass
// past a jump that an integer-valued x never crosses.
Result integerOrFract(Emitter& e, const ir::Instruction& inst, const Operands& ops,
                      RuleContext& c) {
    if (c.integral.empty() || !c.integral[0] || ops[1].varying())
        return moduloByFract(e, inst, ops, c, kFract);
    e.keep(inst);
    const Moments rule = e.callPerComponent("blc_integer_mod_moments", inst.type,
                                            {ops[0].mean, ops[0].var, ops[1].mean});
    return exactAtZero(e, inst.result, rule, {ops[0].var});
}

// degrees and radians: a constant factor.
Result degreesOrRadians(Emitter& e, const ir::Instruction& inst, const Operands& ops,
                        RuleContext&) {
    e.keep(inst);
    const double factor = inst.operandWord(1) == GLSLstd450Degrees ? 180.0 / 3.14159265358979
                                                                   : 3.14159265358979 / 180.0;
    return Moments{inst.result, e.scale(ops[0].var, static_cast<float>(factor * factor)),
                   eachCoefficient(ops[0].linear,
                                   [&](Id g) { return e.scale(g, static_cast<float>(factor)); })};
}

// step(c, f(y)) and step(f(y), c) for f = fract, sin or cos and a deterministic threshold c: the
// probability that y lies where f passes c, a union of intervals of each period, of y itself
// taken as Gaussian (blc_periodic_step_moments). Composing the rules would take f(y) for a
// Gaussian, which a fract that wraps or a sin near its peaks is not. Nothing for other operands.
std::optional<Moments> periodicStep(Emitter& e, const ir::Instruction& inst, const Operands& ops,
                                    const RuleContext& context) {
    if (ops[0].varying() == ops[1].varying() || !isBlcSet(inst, context))  // li20 as published
        return std::nullopt;
    const bool functionIsX = ops[1].varying();  // step(c, f(y)) = [f(y) >= c]
    // `inst` has its operands replaced by their means: its original names f's result.
    const ir::Instruction* original = context.values->definition(inst.result);
    if (original == nullptr) return std::nullopt;
    const ir::Instruction* f = context.values->definition(argument(*original, functionIsX ? 1 : 0));
    if (f == nullptr || f->opcode != Op::OpExtInst) return std::nullopt;
    const std::uint32_t which = f->operandWord(1);
    if (which != GLSLstd450Fract && which != GLSLstd450Sin && which != GLSLstd450Cos)
        return std::nullopt;
    Moments y = context.values->moments(argument(*f, 0));
    if (!context.correlated) y.linear.clear();
    const Id type = inst.type;
    const Id c = ops[functionIsX ? 0 : 1].mean;
    const Id zero = e.constant(type, 0.0F);
    const Id one = e.constant(type, 1.0F);
    Moments t = y;  // the argument in periods
    Id lo = 0;
    Id hi = 0;
    if (which == GLSLstd450Fract) {  // fract(y) >= c on [c, 1)
        lo = e.ext(GLSLstd450FClamp, type, {c, zero, one});
        hi = one;
    } else {  // sin(y) >= c on [0, w) of t = y / 2pi - a, a = asin(c) / 2pi, w = 1/2 - 2a
        const float inverse = 1.0F / (2.0F * std::numbers::pi_v<float>);
        const Id a =
            e.scale(e.ext(GLSLstd450Asin, type,
                          {e.ext(GLSLstd450FClamp, type, {c, e.constant(type, -1.0F), one})}),
                    inverse);
        Id mean = e.sub(e.scale(y.mean, inverse), a);
        if (which == GLSLstd450Cos)
            mean = e.add(mean, e.constant(type, 0.25F));  // cos = sin(+pi/2)
        t = Moments{mean, e.scale(y.var, inverse * inverse),
                    eachCoefficient(y.linear, [&](Id g) { return e.scale(g, inverse); })};
        lo = zero;
        hi = e.sub(e.constant(type, 0.5F), e.scale(a, 2.0F));
    }
    if (!functionIsX) {  // c >= f(y): the complement, [hi, 1) of [0, hi), [0, lo) of [lo, 1)
        const bool fromZero = lo == zero;
        const Id end = fromZero ? hi : lo;
        lo = fromZero ? end : zero;
        hi = fromZero ? one : end;
    }
    // At zero variance the step of f at y's mean, not of f's moments, which then go where
    // nothing else reads them.
    const Id atMean = atArgumentMean(e, inst, argument(*original, functionIsX ? 1 : 0),
                                     *context.values, {{argument(*f, 0), y.mean}});
    const char* function = "blc_periodic_step_moments";
    const std::vector<Id> args = {t.mean, e.materialize(t.var, type), lo, hi};
    Moments rule = momentsWithSlope(e, function, type, args, t);
    return exactAtZero(e, atMean, rule, {y.var});
}

// P(D >= 0) for a normal D of `type` (step's Bernoulli value); the linear part through the
// density of D at 0.
Moments nonNegativeProbability(Emitter& e, const Moments& d, Id type) {
    const std::vector<Id> args = {d.mean,
                                  e.ext(GLSLstd450Sqrt, type, {e.materialize(d.var, type)})};
    Moments p = e.callPerComponent("blc_step_moments", type, args);
    p.linear = throughSlope(e, "blc_step_moments", args, d, p, type);
    return p;
}

// P(x - edge >= 0).
Result step(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext& context) {
    if (Result periodic = periodicStep(e, inst, ops, context)) return periodic;
    return nonNegativeProbability(e, difference(e, ops[1], ops[0]), inst.type);
}

// Clark's maximum, with the operands' covariance where they have linear parts; the result's
// linear part is P(a > b) ga + P(a < b) gb, exactly (Stein's lemma in two variables).
Result maximum(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    const bool min = inst.operandWord(1) == GLSLstd450FMin || inst.operandWord(1) == GLSLstd450NMin;
    auto mean = [&](const Moments& m) {
        return min ? e.op(Op::OpFNegate, inst.type, {m.mean}) : m.mean;
    };
    const Moments& a = ops[0];
    const Moments& b = ops[1];
    std::vector<Id> args = {mean(a), e.materialize(a.var, inst.type), mean(b),
                            e.materialize(b.var, inst.type)};
    const bool linear = !a.linear.empty() || !b.linear.empty();
    if (linear) args.push_back(e.materialize(covariance(e, a, b), inst.type));
    Moments r =
        e.callPerComponent(linear ? "blc_max_cov_moments" : "blc_max_moments", inst.type, args);
    if (min) r.mean = e.op(Op::OpFNegate, inst.type, {r.mean});  // min(a, b) = -max(-a, -b)
    if (linear) {
        const Id first = e.callEach("blc_max_cov_slope", inst.type, args);
        r.linear = combine(e, first, a.linear, e.sub(e.constant(inst.type, 1.0F), first), b.linear);
    }
    return r;
}

// mix(a, b, t) = a + (b - a) t: the mean is mix of the means (t independent of a and b).
Result mix(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    e.keep(inst);
    const Moments& a = ops[0];
    const Moments& b = ops[1];
    const Moments& t = ops[2];
    if (!a.linear.empty() || !b.linear.empty() || !t.linear.empty()) {
        // a + t (b - a), as a sum and a product of correlated values.
        const Moments d = difference(e, b, a);
        const Moments td = product(e, e.mul(t.mean, d.mean), t, d);
        const Id twice = e.scale(covariance(e, a, td), 2.0F);
        Id var = e.add(a.var, td.var);
        if (twice != 0) var = nonNegative(e, e.add(var, twice));
        const Id correction = covariance(e, t, d);
        return Moments{e.add(inst.result, correction), var, plus(e, a.linear, td.linear)};
    }
    const Id rest = e.sub(e.constant(inst.type, 1.0F), t.mean);
    Id var = e.add(e.mul(e.square(rest), a.var), e.mul(e.square(t.mean), b.var));
    if (t.varying()) {
        const Id gap = e.sub(b.mean, a.mean);
        var = e.add(var, e.add(e.mul(e.square(gap), t.var), e.mul(e.add(a.var, b.var), t.var)));
    }
    return Moments{inst.result, var};
}

// |x| = sqrt(x . x) from the moments of x . x, by sqrt's box kernel.
Moments squareRootOf(Emitter& e, const ir::Instruction& inst, const Moments& squared) {
    return momentsWithSlope(e, kSqrt, inst.type, {squared.mean, squared.var}, squared);
}

// |x| with x . x by squaredLength, for x in units of c = max(1, |mean_i|, sd_i) and the result
// scaled back (the length is homogeneous): a vector beyond 1e19, whose squared length leaves the
// floats, keeps a finite length; where c = 1 nothing changes. Under blc a float x's is abs, the
// folded normal.
Moments lengthOf(Emitter& e, const ir::Instruction& inst, const Moments& x, RuleContext& context) {
    const Id type = e.typeOf(x.mean);
    const unsigned n = e.components(type);
    if (isBlcSet(inst, context) && n == 1) return *unary<kAbs>(e, inst, {x}, context);
    const Id f = e.floatType();
    const Id sizes =
        e.ext(GLSLstd450FMax, type,
              {e.ext(GLSLstd450FAbs, type, {x.mean}), e.ext(GLSLstd450Sqrt, type, {x.var})});
    Id c = e.constant(f, 1.0F);
    for (unsigned i = 0; i < n; ++i)
        c = e.ext(GLSLstd450FMax, f, {c, n == 1 ? sizes : e.extract(sizes, i)});
    const Id inverse = e.op(Op::OpFDiv, f, {e.constant(f, 1.0F), c});
    const Moments unit{timesScalar(e, x.mean, inverse),
                       timesScalar(e, timesScalar(e, x.var, inverse), inverse),
                       eachCoefficient(x.linear, [&](Id g) { return timesScalar(e, g, inverse); })};
    const Moments r = squareRootOf(e, inst, squaredLength(e, unit, dotOf(e, unit.mean, unit.mean)));
    return {e.mul(r.mean, c), e.mul(e.mul(r.var, c), c),
            eachCoefficient(r.linear, [&](Id g) { return e.mul(g, c); })};
}

Result length(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext& context) {
    e.keep(inst);
    const Moments& x = ops[0];
    const std::optional<Moments> fract =
        squaredLengthOfFract(e, inst, argumentOf(inst, context), x, context);
    const Moments rule = fract ? squareRootOf(e, inst, *fract) : lengthOf(e, inst, x, context);
    return exactAtZero(e, inst.result, rule, {x.var});
}

// distance(a, b) = |a - b|, the difference exact on the moments and the linear parts.
Result distance(Emitter& e, const ir::Instruction& inst, const Operands& ops,
                RuleContext& context) {
    e.keep(inst);
    const Moments d = difference(e, ops[0], ops[1]);
    return exactAtZero(e, inst.result, lengthOf(e, inst, d, context), {d.var});
}

// x with its components picked by `components`, as a swizzle of x alone picks them.
Moments swizzled(Emitter& e, const Moments& x, const std::vector<std::uint32_t>& components) {
    auto pick = [&](Id v) {
        if (v == 0) return Id{0};
        std::vector<ir::Word> words = {ir::id(v), ir::id(v)};
        for (const std::uint32_t c : components) words.push_back(ir::literal(c));
        return e.op(Op::OpVectorShuffle, e.typeOf(v), words);
    };
    return {pick(x.mean), pick(x.var), eachCoefficient(x.linear, pick)};
}

// cross(a, b) = a.yzx b.zxy - a.zxy b.yzx: two componentwise products by Isserlis, with the
// operands' covariance, and their difference, whose terms are correlated through their linear
// parts (their second-order covariance left out, as a dot product's). Exact for a deterministic
// b, or a.
Result cross(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    e.keep(inst);
    const std::vector<std::uint32_t> yzx = {1, 2, 0};
    const std::vector<std::uint32_t> zxy = {2, 0, 1};
    auto term = [&](const std::vector<std::uint32_t>& left,
                    const std::vector<std::uint32_t>& right) {
        const Moments a = swizzled(e, ops[0], left);
        const Moments b = swizzled(e, ops[1], right);
        return product(e, e.mul(a.mean, b.mean), a, b);
    };
    const Moments p = term(yzx, zxy);
    const Moments q = term(zxy, yzx);
    return exactAtZero(e, inst.result, difference(e, p, q), {ops[0].var, ops[1].var});
}

// reflect(i, n) = i - 2 dot(n, i) n: the dot product, its product with n and the difference,
// each with the covariances of the linear parts, and the residuals' share of Cov(i, 2 (n . i) n),
// 2 n^2 r per component (to first order in n), which the linear parts do not carry. Exact for a
// deterministic n (the map I - 2 n n^T).
Result reflect(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    e.keep(inst);
    const Moments& i = ops[0];
    const Moments& n = ops[1];
    const Moments d = dotProduct(e, dotOf(e, n.mean, i.mean), n, i);
    const Moments twice{e.scale(d.mean, 2.0F), e.scale(d.var, 4.0F),
                        eachCoefficient(d.linear, [&](Id g) { return e.scale(g, 2.0F); })};
    const Moments t = vectorScalarProduct(e, timesScalar(e, n.mean, twice.mean), n, twice);
    Moments rule = difference(e, i, t);
    if (const Id r = residual(e, i); r != 0)
        rule.var = nonNegative(e, e.sub(rule.var, e.scale(e.mul(e.square(n.mean), r), 4.0F)));
    return exactAtZero(e, inst.result, rule, {i.var, n.var});
}

// refract(i, n, eta) = eta i - (eta d + sqrt(k)) n for k = 1 - eta^2 (1 - d^2) >= 0, d = n . i,
// and 0 where k < 0 (total internal reflection), for a deterministic eta: d by the dot product,
// k through d's square (Isserlis), sqrt(max(k, 0)) by the max's point mass
// (blc_power_of_max_linear), the vector by the products and differences with their
// covariances, and the mask [k >= 0] by k's normal probability as a factor of it. Approximate:
// k is a quadratic of d, not a normal, and the mask is independent of the vector but for their
// linear parts.
Result refraction(Emitter& e, const ir::Instruction& inst, const Operands& ops,
                  RuleContext& context) {
    if (ops[2].varying()) {
        context.why = "refract() with a varying eta (write it with dot, sqrt and a select)";
        return std::nullopt;
    }
    e.keep(inst);
    const Moments& i = ops[0];
    const Moments& n = ops[1];
    const Id f = e.floatType();
    const Id eta = ops[2].mean;
    const Id eta2 = e.mul(eta, eta);
    const auto timesConstant = [&](const Moments& x, Id c) {
        return Moments{timesScalar(e, x.mean, c),
                       x.var == 0 ? 0 : timesScalar(e, x.var, e.mul(c, c)),
                       eachCoefficient(x.linear, [&](Id g) { return timesScalar(e, g, c); })};
    };
    const Moments d = dotProduct(e, dotOf(e, n.mean, i.mean), n, i);
    const Moments d2 = square(e, e.mul(d.mean, d.mean), d);
    Moments k = timesConstant(d2, eta2);
    k.mean = e.add(e.sub(e.constant(f, 1.0F), eta2), k.mean);
    k.var = heldToFloats(e, k.var);  // eta^2 times a square's variance near the largest float
    const std::vector<Id> root =
        e.callParts("blc_power_of_max_linear", f,
                    {k.mean, e.materialize(k.var, f), e.constant(f, 0.0F), e.constant(f, 0.5F)}, 3);
    Moments s{root[0], root[1]};
    s.linear = throughSlopeValue(e, root[2], k, s, f);
    const Moments t = difference(e, timesConstant(d, eta), timesConstant(s, e.constant(f, -1.0F)));
    const Moments r = difference(e, timesConstant(i, eta),
                                 vectorScalarProduct(e, timesScalar(e, n.mean, t.mean), n, t));
    const Moments c = nonNegativeProbability(e, k, f);
    Moments rule = vectorScalarProduct(e, timesScalar(e, r.mean, c.mean), r, c);
    // Where the products of spreads leave the floats (blc:linear's spreads near the largest
    // float), the value at the means, as the original computes it.
    const Id boolType = e.asBool(inst.type);
    const Id beyond =
        e.op(Op::OpLogicalOr, boolType,
             {e.op(Op::OpIsNan, boolType, {rule.mean}), e.op(Op::OpIsInf, boolType, {rule.mean})});
    rule.mean = e.op(Op::OpSelect, inst.type, {beyond, inst.result, rule.mean});
    return exactAtZero(e, inst.result, rule, {i.var, n.var});
}

// faceforward(n, i, nref) = dot(nref, i) < 0 ? n : -n = (1 - 2c) n for c = [dot(nref, i) >= 0]:
// step's normal probability of the dot product and its product with n, with the covariance of
// their linear parts. Given P(c) that is the mixture of n and -n exactly where c and n are
// independent ((1 - 2c)^2 = 1); a dot product of exactly 0 gives -n, as GLSL's does.
Result faceForward(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    e.keep(inst);
    const Moments& n = ops[0];
    const Moments d = dotProduct(e, dotOf(e, ops[2].mean, ops[1].mean), ops[2], ops[1]);
    const Id f = e.floatType();
    const Moments c = nonNegativeProbability(e, d, f);
    const Moments w{e.sub(e.constant(f, 1.0F), e.scale(c.mean, 2.0F)), e.scale(c.var, 4.0F),
                    eachCoefficient(c.linear, [&](Id g) { return e.scale(g, -2.0F); })};
    const Moments rule = vectorScalarProduct(e, timesScalar(e, n.mean, w.mean), n, w);
    return exactAtZero(e, inst.result, rule, {n.var, ops[1].var, ops[2].var});
}

// x / |x| as x * |x|^-1, the two treated as independent (approximate), then held to the
// identity sum E[n_i^2] = 1 of a unit vector, which the independence breaks (by 20-30% on the
// bumped normals): the means scaled by 1 / sqrt(s), the variances by 1 / s, for
// s = sum (mean_i^2 + var_i).
Result normalize(Emitter& e, const ir::Instruction& inst, const Operands& ops,
                 RuleContext& context) {
    e.keep(inst);
    const Moments squared = squaredLengthOfArgument(e, inst, ops[0], context);
    const std::vector<Id> args = {squared.mean, squared.var};
    Moments inverse = momentsWithSlope(e, kInverseSqrt, e.floatType(), args, squared);
    const Moments& x = ops[0];
    const Moments p = vectorScalarProduct(e, timesScalar(e, x.mean, inverse.mean), x, inverse);
    const Id second = sumComponents(e, e.add(e.square(p.mean), p.var));
    const Id unit = e.ext(GLSLstd450InverseSqrt, e.floatType(), {second});
    // Where the squared lengths leave the floats (components or spreads beyond 1e19), the value
    // at the means, as the original computes it, with no variance.
    const Id boolType = e.asBool(e.floatType());
    auto infinite = [&](Id x) {
        return e.op(Op::OpLogicalOr, boolType,
                    {e.op(Op::OpIsInf, boolType, {x}), e.op(Op::OpIsNan, boolType, {x})});
    };
    const Id beyond = e.op(Op::OpLogicalOr, boolType, {infinite(squared.mean), infinite(second)});
    auto within = [&](Id value, Id otherwise) {
        if (value == 0) return value;
        const Id type = e.typeOf(value);
        const unsigned n = e.components(type);
        const Id pick = n == 1 ? beyond : e.construct(e.asBool(type), std::vector<Id>(n, beyond));
        return e.op(Op::OpSelect, type, {pick, otherwise, value});
    };
    const Id zero = e.constant(inst.type, 0.0F);
    const Moments rule{
        within(timesScalar(e, p.mean, unit), inst.result),
        within(timesScalar(e, p.var, e.square(unit)), zero),
        eachCoefficient(p.linear, [&](Id g) { return within(timesScalar(e, g, unit), zero); })};
    return exactAtZero(e, inst.result, rule, {x.var});
}

// The second-order Taylor form; its linear part from the gradient at the means. Under blc the
// normal is wrapped as atan2 wraps (blc_atan2_terms), the gradient times the wrap's slope, but
// for an angle read only through functions of period 2 pi (blc_angle_moments): its cut at +-pi
// is invisible to them, and the wrapped law, bimodal there, would pass for a normal of a turn's
// spread. Other sets hold the normal to atan2's range (blc_atan2_moments).
Result atan2(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext& context) {
    const std::vector<Id> args = {ops[0].mean, e.materialize(ops[0].var, inst.type), ops[1].mean,
                                  e.materialize(ops[1].var, inst.type)};
    const bool blc = isBlcSet(inst, context);
    const bool wrapped = blc && !context.values->readPeriodically(inst.result);
    Moments r;
    Id slope = 0;
    if (wrapped) {
        const std::vector<Id> terms = e.callParts("blc_atan2_terms", inst.type, args, 3);
        r = {terms[0], terms[1]};
        slope = terms[2];
    } else {
        r = e.callPerComponent(blc ? "blc_angle_moments" : "blc_atan2_moments", inst.type, args);
    }
    if (ops[0].linear.empty() && ops[1].linear.empty()) return r;
    std::vector<Id> gradient =
        e.callParts("blc_atan2_gradient", inst.type, {ops[0].mean, ops[1].mean}, 2);
    if (slope != 0)
        for (Id& g : gradient) g = e.mul(g, slope);
    r.linear = combine(e, gradient[0], ops[0].linear, gradient[1], ops[1].linear);
    return r;
}

// x^q of max(u, c), for a float u unbounded above, a deterministic c >= 0 and q > 0 (sqrt:
// q = 1/2): the point mass at c and x^q over u's normal above it (blc_power_of_max_moments),
// under blc; nothing where the argument is no such max.
std::optional<Moments> powerOfMax(Emitter& e, const ir::Instruction& inst, Id q,
                                  const RuleContext& context) {
    if (!isBlcSet(inst, context) || e.components(inst.type) != 1) return std::nullopt;
    const ir::Instruction* max = context.values->definition(argumentOf(inst, context));
    if (max == nullptr || max->opcode != Op::OpExtInst ||
        (max->operandWord(1) != GLSLstd450FMax && max->operandWord(1) != GLSLstd450NMax))
        return std::nullopt;
    for (std::size_t k = 0; k < 2; ++k) {
        const Id c = argument(*max, 1 - k);
        Moments u = context.values->moments(argument(*max, k));
        // u bounded above (a cosine R . V) keeps the max's bounded-base rule: u's normal on the
        // whole line would put mass above the bound, which a large q turns into most of the mean.
        if (!u.varying() || context.values->moments(c).varying() ||
            !(context.values->range(c).lo >= 0.0) ||
            std::isfinite(context.values->range(argument(*max, k)).hi))
            continue;
        if (!context.correlated) u.linear.clear();
        const std::vector<Id> args = {u.mean, e.materialize(u.var, inst.type),
                                      context.values->moments(c).mean, q};
        e.keep(inst);
        const Moments rule = momentsWithSlope(e, "blc_power_of_max_moments", inst.type, args, u);
        return exactAtZero(e, inst.result, rule, {u.var});
    }
    return std::nullopt;
}

// |x| under blc: each component that is an affine function of fract (a triangle wave
// abs(mod(t, 2) - 1) of repeated boxes, abs(fract(t) - 0.5)) integrated against t's Gaussian
// over the periods (blc_abs_of_fract_moments), where the folded normal would take a value that
// wraps within the pixel, near both -1 and 1, for one near 0; the other components by the
// folded normal. Elsewhere the folded normal.
Result absolute(Emitter& e, const ir::Instruction& inst, const Operands& ops,
                RuleContext& context) {
    const unsigned n = e.components(inst.type);
    std::vector<std::optional<AffineOfFract>> affine(n);
    bool any = false;
    const ir::Instruction* source =
        isBlcSet(inst, context) ? context.values->definition(inst.result) : nullptr;
    if (source != nullptr)
        for (unsigned i = 0; i < n; ++i)
            any = (affine[i] = integrableFract(e, *context.values, argument(*source, 0),
                                               n == 1 ? kWhole : i))
                      .has_value() ||
                  any;
    if (!any) return unary<kAbs>(e, inst, ops, context);
    std::map<Id, Id> seeds;
    for (const std::optional<AffineOfFract>& a : affine)
        if (a) seeds[a->t] = context.values->moments(a->t).mean;
    const Id atMean = atArgumentMean(e, inst, argument(*source, 0), *context.values, seeds);
    const Id f = e.floatType();
    std::vector<Moments> parts;
    std::size_t k = 0;
    for (unsigned i = 0; i < n; ++i) {
        const Moments c = componentOf(e, ops[0], n == 1 ? kWhole : i);
        parts.push_back(affine[i]
                            ? ofFract(e, *context.values, *affine[i], context.correlated,
                                      "blc_abs_of_fract_moments")
                            : momentsWithSlope(e, kAbs, f, {c.mean, e.materialize(c.var, f)}, c));
        k = std::max(k, parts.back().linear.size());
    }
    const auto joined = [&](const std::function<Id(const Moments&)>& of) {
        std::vector<Id> components;
        for (const Moments& m : parts) components.push_back(e.materialize(of(m), f));
        return n == 1 ? components[0] : e.construct(inst.type, components);
    };
    Moments rule{joined([](const Moments& m) { return m.mean; }),
                 joined([](const Moments& m) { return m.var; })};
    for (std::size_t j = 0; j < k; ++j) {
        bool present = false;
        for (const Moments& m : parts) present = present || coefficient(m.linear, j) != 0;
        rule.linear.push_back(
            present ? joined([&](const Moments& m) { return coefficient(m.linear, j); }) : 0);
    }
    return exactAtZero(e, atMean, rule, {ops[0].var});
}

Result squareRoot(Emitter& e, const ir::Instruction& inst, const Operands& ops,
                  RuleContext& context) {
    if (auto r = powerOfMax(e, inst, e.constant(e.floatType(), 0.5F), context)) return r;
    return unary<kSqrt>(e, inst, ops, context);
}

Result powerRule(Emitter& e, const ir::Instruction& inst, const Operands& ops,
                 RuleContext& context) {
    if (!ops[1].varying() && context.ranges.size() == 2 && context.ranges[1].lo > 0.0)
        if (auto r = powerOfMax(e, inst, ops[1].mean, context)) return r;
    return power<kBoundedPower>(e, inst, ops, context);
}

}  // namespace

// The table, from the instructions' records (core_instructions.cpp, glsl_functions.cpp).
const RuleTables& blcRules() {
    static const RuleTables tables = [] {
        RuleTables t;
        for (const auto& [op, record] : coreInstructions())
            if (record.blc) t.core.emplace(op, *record.blc);
        for (const auto& [function, record] : glslFunctions())
            if (record.blc) t.glsl.emplace(function, *record.blc);
        return t;
    }();
    return tables;
}

namespace blc_rule {

const Handler negate = rules::negate;
const Handler sum = rules::addOrSubtract;
const Handler product = rules::multiply;
const Handler quotient = rules::divide;
const Handler modulo = rules::integerOrFract;
const Handler dotProduct = rules::dot;
const Handler vectorTimesScalar = rules::vectorTimesScalar;
const Handler linearMap = rules::matrixVector;
const Handler perComponent = rules::composite;
const Handler mixture = rules::select;
const Handler probability = rules::compare;
const Handler logical = rules::logical;
const Handler equality = rules::equality;
const Handler fma = rules::fma;
const Handler exponential = rules::exponential;
const Handler absolute = rules::absolute;
const Handler fract = rules::fract;
const Handler constantFactor = rules::degreesOrRadians;
const Handler squareRoot = rules::squareRoot;
const Handler power = rules::powerRule;
const Handler step = rules::step;
const Handler maximum = rules::maximum;
const Handler mix = rules::mix;
const Handler length = rules::length;
const Handler distance = rules::distance;
const Handler cross = rules::cross;
const Handler reflect = rules::reflect;
const Handler faceForward = rules::faceForward;
const Handler refraction = rules::refraction;
const Handler normalize = rules::normalize;
const Handler atan2 = rules::atan2;

}  // namespace blc_rule
}  // namespace blc::rules
