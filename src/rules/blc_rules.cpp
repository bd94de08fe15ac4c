// The blc rule set: the most accurate rule known for each instruction (rules.md §1, §2, §6).
// Products and sums treat their operands as independent; an operand used twice (x * x) is
// recognised. Rules whose formula is not exactly the original at zero variance select the
// original there, so a shader given zero variance computes what it computed before.
#include "rules/rule_helpers.hpp"
#include "rules/rule_sets.hpp"

#include "ir/binary.hpp"
#include "ir/glsl_std_450_names.hpp"

#include <spirv-tools/libspirv.hpp>

#include <map>

namespace blc::rules {
namespace {

using ir::Id;
using spv::Op;
using Result = std::optional<Moments>;
using Operands = std::vector<Moments>;

// ---- core arithmetic ------------------------------------------------------------------------

Result negate(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    e.keep(inst);
    return Moments{inst.result, ops[0].var};
}

Result addOrSubtract(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    e.keep(inst);
    return Moments{inst.result, e.add(ops[0].var, ops[1].var)};
}

Result multiply(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    e.keep(inst);
    const bool same = inst.operandWord(0) == inst.operandWord(1);
    const Id var = productVariance(e, ops[0], ops[1], same);
    if (same) return Moments{e.add(inst.result, ops[0].var), var};  // E[X^2] = m^2 + v
    return Moments{inst.result, var};
}

Result divide(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    e.keep(inst);
    if (!ops[1].varying())
        return Moments{inst.result,
                       e.op(Op::OpFDiv, inst.type, {ops[0].var, e.square(ops[1].mean)})};
    // a * (1/b), with 1/b by the power rule (approximate).
    const Moments inverse =
        e.callPerComponent("blc_power_moments", inst.type,
                           {ops[1].mean, ops[1].var, e.constant(e.floatType(), -1.0F)});
    const Moments rule{e.mul(ops[0].mean, inverse.mean),
                       productVariance(e, ops[0], inverse, false)};
    return exactAtZero(e, inst.result, rule, {ops[0].var, ops[1].var});
}

// The moments of x . x for a varying x, given the dot product of its means: E = |m|^2 + sum v,
// Var = sum 4 m^2 v + 2 v^2.
Moments squaredLength(Emitter& e, const Moments& x, Id meansSquared) {
    const Id var = e.add(dotOf(e, e.scale(e.square(x.mean), 4.0F), x.var),
                         e.scale(dotOf(e, x.var, x.var), 2.0F));
    return {e.add(meansSquared, sumComponents(e, x.var)), var};
}

Result dot(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    e.keep(inst);
    const Moments& a = ops[0];
    const Moments& b = ops[1];
    if (inst.operandWord(0) == inst.operandWord(1)) return squaredLength(e, a, inst.result);
    const Id var =
        e.add(e.add(dotOf(e, e.square(a.mean), b.var), dotOf(e, e.square(b.mean), a.var)),
              dotOf(e, a.var, b.var));
    return Moments{inst.result, var};
}

Result vectorTimesScalar(Emitter& e, const ir::Instruction& inst, const Operands& ops,
                         RuleContext&) {
    e.keep(inst);
    auto times = [&](Id vector, Id scalar) {
        return vector == 0 || scalar == 0
                   ? 0
                   : e.op(Op::OpVectorTimesScalar, inst.type, {vector, scalar});
    };
    const Moments& v = ops[0];
    const Moments& s = ops[1];
    const Id var = e.add(e.add(times(e.square(v.mean), s.var), times(v.var, e.square(s.mean))),
                         times(v.var, s.var));
    return Moments{inst.result, var};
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
        return Moments{inst.result, rebuild(true)};
    }
    return Moments{rebuild(false), rebuild(true)};
}

// select(c, a, b): per component, with a varying condition, the mixture of a and b.
Result select(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    const Moments& c = ops[0];
    const Moments& a = ops[1];
    const Moments& b = ops[2];
    if (e.isBoolType(inst.type)) {  // of probabilities: P(c) P(a) + (1 - P(c)) P(b)
        const Id type = e.asFloat(inst.type);
        const Id pa = probability(e, a, inst.type);
        const Id pb = probability(e, b, inst.type);
        if (!c.varying()) return bernoulli(e, e.op(Op::OpSelect, type, {c.mean, pa, pb}));
        return bernoulli(e, e.ext(GLSLstd450FMix, type, {pb, pa, c.mean}));
    }
    if (!c.varying()) {
        e.keep(inst);
        return Moments{inst.result, e.op(Op::OpSelect, inst.type,
                                         {c.mean, e.materialize(a.var, inst.type),
                                          e.materialize(b.var, inst.type)})};
    }
    return e.callPerComponent(
        "blc_mixture", inst.type,
        {c.mean, a.mean, e.materialize(a.var, inst.type), b.mean, e.materialize(b.var, inst.type)});
}

Result compare(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    const Id spread = e.ext(GLSLstd450Sqrt, e.asFloat(inst.type), {e.add(ops[0].var, ops[1].var)});
    return orderingProbability(e, inst, ops, spread);
}

Result logical(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    const Id type = e.asFloat(inst.type);
    const Id one = e.constant(type, 1.0F);
    const Id pa = probability(e, ops[0], inst.type);
    if (inst.opcode == Op::OpLogicalNot) return bernoulli(e, e.sub(one, pa));
    const Id pb = probability(e, ops[1], inst.type);
    const Id both = e.mul(pa, pb);  // independent conditions
    if (inst.opcode == Op::OpLogicalAnd) return bernoulli(e, both);
    if (inst.opcode == Op::OpLogicalOr) return bernoulli(e, e.sub(e.add(pa, pb), both));
    // Equal: both or neither.
    const Id equal = e.add(both, e.mul(e.sub(one, pa), e.sub(one, pb)));
    return bernoulli(e, inst.opcode == Op::OpLogicalEqual ? equal : e.sub(one, equal));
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

Result fma(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    e.keep(inst);
    const bool same = argument(inst, 0) == argument(inst, 1);
    const Id var = e.add(productVariance(e, ops[0], ops[1], same), ops[2].var);
    return Moments{same ? e.add(inst.result, ops[0].var) : inst.result, var};
}

constexpr char kSin[] = "blc_sin_moments";
constexpr char kCos[] = "blc_cos_moments";
constexpr char kExp[] = "blc_exp_moments";
constexpr char kAbs[] = "blc_abs_moments";
constexpr char kSign[] = "blc_sign_moments";
constexpr char kFract[] = "blc_fract_moments";
constexpr char kFloor[] = "blc_floor_moments";
constexpr char kSqrt[] = "blc_sqrt_moments";
constexpr char kInverseSqrt[] = "blc_inversesqrt_moments";
constexpr char kLog[] = "blc_log_moments";
constexpr char kClamp[] = "blc_clamp_moments";
constexpr char kCeil[] = "blc_ceil_moments";
constexpr char kRound[] = "blc_round_moments";
constexpr char kRoundEven[] = "blc_roundeven_moments";
constexpr char kExp2[] = "blc_exp2_moments";
constexpr char kLog2[] = "blc_log2_moments";
constexpr char kAtan[] = "blc_atan_moments";
constexpr char kGaussianExp[] = "blc_gaussian_exp_moments";
constexpr char kGaussianSin[] = "blc_gaussian_sin_moments";
constexpr char kBoundedPower[] = "blc_bounded_power_moments";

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
Result scaled(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    e.keep(inst);
    const double factor = inst.operandWord(1) == GLSLstd450Degrees ? 180.0 / 3.14159265358979
                                                                   : 3.14159265358979 / 180.0;
    return Moments{inst.result, e.scale(ops[0].var, static_cast<float>(factor * factor))};
}
constexpr char kSmoothStep[] = "blc_smoothstep_moments";

Result step(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    const Moments& edge = ops[0];
    const Moments& x = ops[1];
    const Id s = e.ext(GLSLstd450Sqrt, inst.type, {e.add(edge.var, x.var)});
    return e.callPerComponent("blc_comparison_moments", inst.type,
                              {e.sub(x.mean, edge.mean), s, e.constantBool(false)});
}

Result maximum(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    const bool min = inst.operandWord(1) == GLSLstd450FMin || inst.operandWord(1) == GLSLstd450NMin;
    auto mean = [&](const Moments& m) {
        return min ? e.op(Op::OpFNegate, inst.type, {m.mean}) : m.mean;
    };
    Moments r = e.callPerComponent("blc_max_moments", inst.type,
                                   {mean(ops[0]), e.materialize(ops[0].var, inst.type),
                                    mean(ops[1]), e.materialize(ops[1].var, inst.type)});
    if (min) r.mean = e.op(Op::OpFNegate, inst.type, {r.mean});  // min(a, b) = -max(-a, -b)
    return r;
}

// mix(a, b, t) = a + (b - a) t: the mean is mix of the means (t independent of a and b).
Result mix(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    e.keep(inst);
    const Moments& a = ops[0];
    const Moments& b = ops[1];
    const Moments& t = ops[2];
    const Id one = e.constant(inst.type, 1.0F);
    const Id rest = e.sub(one, t.mean);
    Id var = e.add(e.mul(e.square(rest), a.var), e.mul(e.square(t.mean), b.var));
    if (t.varying()) {
        const Id gap = e.sub(b.mean, a.mean);
        var = e.add(var, e.add(e.mul(e.square(gap), t.var), e.mul(e.add(a.var, b.var), t.var)));
    }
    return Moments{inst.result, var};
}

Result length(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    e.keep(inst);
    const Moments squared = squaredLength(e, ops[0], dotOf(e, ops[0].mean, ops[0].mean));
    const Moments rule = e.callPerComponent(kSqrt, inst.type, {squared.mean, squared.var});
    return exactAtZero(e, inst.result, rule, {ops[0].var});
}

// x / |x| as x * |x|^-1, the two treated as independent (approximate), then held to the
// identity sum E[n_i^2] = 1 of a unit vector, which the independence breaks (by 20-30% on the
// bumped normals): the means scaled by 1 / sqrt(s), the variances by 1 / s, for
// s = sum (mean_i^2 + var_i).
Result normalize(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    e.keep(inst);
    const Moments squared = squaredLength(e, ops[0], dotOf(e, ops[0].mean, ops[0].mean));
    const Moments inverse =
        e.callPerComponent(kInverseSqrt, e.floatType(), {squared.mean, squared.var});
    const Moments& x = ops[0];
    auto times = [&](Id vector, Id scalar) {
        if (vector == 0 || scalar == 0) return Id{0};
        return e.components(inst.type) == 1
                   ? e.mul(vector, scalar)
                   : e.op(Op::OpVectorTimesScalar, inst.type, {vector, scalar});
    };
    const Id mean = times(x.mean, inverse.mean);
    const Id var =
        e.add(e.add(times(e.square(x.mean), inverse.var), times(x.var, e.square(inverse.mean))),
              times(x.var, inverse.var));
    const Id second = sumComponents(e, e.add(e.square(mean), var));
    const Id unit = e.ext(GLSLstd450InverseSqrt, e.floatType(), {second});
    const Moments rule{times(mean, unit), times(var, e.square(unit))};
    return exactAtZero(e, inst.result, rule, {x.var});
}

Result atan2(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    return e.callPerComponent("blc_atan2_moments", inst.type,
                              {ops[0].mean, e.materialize(ops[0].var, inst.type), ops[1].mean,
                               e.materialize(ops[1].var, inst.type)});
}

// ---- the table ------------------------------------------------------------------------------

}  // namespace

const RuleTables& blcRules() {
    static const RuleTables tables = {
        {
            {Op::OpFNegate, {"negate", true, 0, negate}},
            {Op::OpFAdd, {"sum", true, 1, addOrSubtract}},
            {Op::OpFSub, {"sum", true, 1, addOrSubtract}},
            {Op::OpFMul, {"product", true, 5, multiply}},
            {Op::OpFDiv, {"quotient", false, 8, divide}},
            {Op::OpFMod,
             {"mod as fract (exact), or over the integers (approximate)", false, 60,
              integerOrFract}},
            {Op::OpDot, {"dot product", true, 6, dot}},
            {Op::OpVectorTimesScalar, {"product", true, 5, vectorTimesScalar}},
            {Op::OpMatrixTimesVector, {"linear map", true, 6, matrixVector}},
            {Op::OpVectorTimesMatrix, {"linear map", true, 6, matrixVector}},
            {Op::OpCompositeConstruct, {"per component", true, 1, composite}},
            {Op::OpCompositeExtract, {"per component", true, 1, composite}},
            {Op::OpCompositeInsert, {"per component", true, 1, composite}},
            {Op::OpVectorShuffle, {"per component", true, 1, composite}},
            {Op::OpCopyObject, {"per component", true, 1, composite}},
            {Op::OpSelect, {"mixture", true, 8, select}},
            {Op::OpFOrdLessThan, {"probability", true, 20, compare}},
            {Op::OpFOrdGreaterThan, {"probability", true, 20, compare}},
            {Op::OpFOrdLessThanEqual, {"probability", true, 20, compare}},
            {Op::OpFOrdGreaterThanEqual, {"probability", true, 20, compare}},
            {Op::OpFUnordLessThan, {"probability", true, 20, compare}},
            {Op::OpFUnordGreaterThan, {"probability", true, 20, compare}},
            {Op::OpFUnordLessThanEqual, {"probability", true, 20, compare}},
            {Op::OpFUnordGreaterThanEqual, {"probability", true, 20, compare}},
            {Op::OpLogicalAnd, {"independent conjunction", false, 3, logical}},
            {Op::OpLogicalOr, {"independent disjunction", false, 4, logical}},
            {Op::OpLogicalNot, {"complement", true, 2, logical}},
            {Op::OpLogicalEqual, {"independent equality", false, 6, logical}},
            {Op::OpLogicalNotEqual, {"independent equality", false, 6, logical}},
            {Op::OpFOrdEqual, {"probability 0", true, 4, equality}},
            {Op::OpFUnordEqual, {"probability 0", true, 4, equality}},
            {Op::OpFOrdNotEqual, {"probability 1", true, 4, equality}},
            {Op::OpFUnordNotEqual, {"probability 1", true, 4, equality}},
        },
        {
            {GLSLstd450Fma, {"product and sum", true, 6, fma}},
            {GLSLstd450Sin,
             {"Gaussian closed form, or the truncated Gaussian on a bounded range", false, 150,
              clampedDomain<kGaussianSin, kSin>}},
            {GLSLstd450Cos, {"Gaussian closed form", true, 12, unary<kCos>}},
            {GLSLstd450Exp,
             {"log-normal, or the truncated Gaussian on a bounded range", false, 150,
              clampedDomain<kGaussianExp, kExp>}},
            {GLSLstd450FAbs, {"folded normal", true, 25, unary<kAbs>}},
            {GLSLstd450FSign, {"normal probability", true, 20, unary<kSign>}},
            {GLSLstd450Fract, {"erf sum or Fourier series", true, 120, unary<kFract>}},
            {GLSLstd450Floor, {"erf sum or Fourier series", true, 120, unary<kFloor>}},
            {GLSLstd450Ceil, {"floor of the negation", true, 120, unary<kCeil>}},
            {GLSLstd450Round, {"floor of x + 1/2", true, 120, unary<kRound>}},
            {GLSLstd450RoundEven, {"floor of x + 1/2", true, 120, unary<kRoundEven>}},
            {GLSLstd450Exp2, {"log-normal", true, 8, unary<kExp2>}},
            {GLSLstd450Log2, {"box kernel", false, 20, unary<kLog2>}},
            {GLSLstd450Degrees, {"constant factor", true, 2, scaled}},
            {GLSLstd450Radians, {"constant factor", true, 2, scaled}},
            {GLSLstd450Atan, {"second-order Taylor", false, 12, unary<kAtan>}},
            {GLSLstd450Sqrt, {"box kernel", false, 20, unary<kSqrt>}},
            {GLSLstd450InverseSqrt, {"box kernel", false, 20, unary<kInverseSqrt>}},
            {GLSLstd450Log, {"box kernel", false, 20, unary<kLog>}},
            {GLSLstd450Pow,
             {"box kernel, or the truncated Gaussian on a base bounded above", false, 150,
              power<kBoundedPower>}},
            {GLSLstd450Step, {"normal probability", true, 20, step}},
            {GLSLstd450FMax, {"Clark's maximum", true, 30, maximum}},
            {GLSLstd450FMin, {"Clark's maximum", true, 30, maximum}},
            {GLSLstd450NMax, {"Clark's maximum", true, 30, maximum}},
            {GLSLstd450NMin, {"Clark's maximum", true, 30, maximum}},
            {GLSLstd450NClamp, {"clamped moments", true, 60, clamp<kClamp>}},
            {GLSLstd450FClamp, {"clamped moments", true, 60, clamp<kClamp>}},
            {GLSLstd450SmoothStep,
             {"clamped polynomial moments", true, 80, smoothstep<kSmoothStep>}},
            {GLSLstd450FMix, {"linear, independent weight", false, 8, mix}},
            {GLSLstd450Length, {"box kernel on the squared length", false, 30, length}},
            {GLSLstd450Normalize, {"box kernel on the squared length", false, 40, normalize}},
            {GLSLstd450Atan2, {"second-order Taylor", false, 20, atan2}},
        }};
    return tables;
}

}  // namespace blc::rules
