// The dorn rule set: Dorn et al. 2015 as Yang & Barnes re-implemented it (docs/rules.md §3). A
// standard deviation s is propagated (the variance carried is s^2): s(a + b) = sa + sb,
// s(c a) = |c| sa, s(a b) = sa sb, s(a / b) = sa / sb; a function of one argument passes s
// through, and anything else takes the mean of its varying operands' s. Arithmetic is evaluated
// on the means; library functions take their means from the closed forms of §2 fed with s.
#include "rules/rule_helpers.hpp"
#include "rules/rule_sets.hpp"

#include <algorithm>

namespace blc::rules {
namespace {

using spv::Op;
using Result = std::optional<Moments>;
using Operands = std::vector<Moments>;

Id deviation(Emitter& e, Id var) {
    return var == 0 ? 0 : e.ext(GLSLstd450Sqrt, e.typeOf(var), {var});
}

Id absolute(Emitter& e, Id value) { return e.ext(GLSLstd450FAbs, e.typeOf(value), {value}); }

// s(a b) per component, for a and b of one type: sa sb where both vary, |c| s for a constant c.
Id productDeviation(Emitter& e, const Moments& a, const Moments& b) {
    if (a.varying() && b.varying()) return e.mul(deviation(e, a.var), deviation(e, b.var));
    if (a.varying()) return e.mul(absolute(e, b.mean), deviation(e, a.var));
    if (b.varying()) return e.mul(absolute(e, a.mean), deviation(e, b.var));
    return 0;
}

// s^2, kept below the largest float: s(a / b) = sa / sb grows without bound as sb shrinks, and an
// infinite variance would turn the closed forms downstream into NaN.
Id varianceOf(Emitter& e, Id s) {
    if (s == 0) return 0;
    const Id type = e.typeOf(s);
    return e.ext(GLSLstd450FMin, type, {e.square(s), e.constant(type, 3.4e38F)});
}

Moments keptWithDeviation(Emitter& e, const ir::Instruction& inst, Id s) {
    e.keep(inst);
    return {inst.result, varianceOf(e, s)};
}

Result sum(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    if (!ops[0].varying() || !ops[1].varying()) {
        e.keep(inst);
        return Moments{inst.result, e.add(ops[0].var, ops[1].var)};
    }
    return keptWithDeviation(e, inst, e.add(deviation(e, ops[0].var), deviation(e, ops[1].var)));
}

Result product(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    return keptWithDeviation(e, inst, productDeviation(e, ops[0], ops[1]));
}

Result quotient(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    const Moments& a = ops[0];
    const Moments& b = ops[1];
    if (!b.varying()) {
        e.keep(inst);
        return Moments{inst.result, e.op(Op::OpFDiv, inst.type, {a.var, e.square(b.mean)})};
    }
    if (!a.varying()) {  // s(c / b) = 0 / sb
        e.keep(inst);
        return Moments{inst.result, 0};
    }
    // sa / sb, which has no limit as sb goes to 0: there, b counts as the constant it is.
    e.keep(inst);
    const Id byConstant = e.op(Op::OpFDiv, inst.type, {a.var, e.square(b.mean)});
    const Id byDeviation =
        e.ext(GLSLstd450FMin, inst.type,
              {e.op(Op::OpFDiv, inst.type, {a.var, b.var}), e.constant(inst.type, 3.4e38F)});
    const Id certain =
        e.op(Op::OpFOrdEqual, e.asBool(inst.type), {b.var, e.constant(inst.type, 0.0F)});
    return Moments{inst.result, e.op(Op::OpSelect, inst.type, {certain, byConstant, byDeviation})};
}

Result dot(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    return keptWithDeviation(e, inst, sumComponents(e, productDeviation(e, ops[0], ops[1])));
}

Result vectorTimesScalar(Emitter& e, const ir::Instruction& inst, const Operands& ops,
                         RuleContext&) {
    const unsigned n = e.components(inst.type);
    const Moments scalar{
        e.construct(inst.type, std::vector<Id>(n, ops[1].mean)),
        ops[1].var == 0 ? 0 : e.construct(inst.type, std::vector<Id>(n, ops[1].var))};
    return keptWithDeviation(e, inst, productDeviation(e, ops[0], scalar));
}

// s(M x) = |M| s(x) for a deterministic M.
Result matrixVector(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext& c) {
    const std::optional<Moments> r = linearMap(
        e, inst, ops, c, [&](Id column) { return absolute(e, column); },
        [&](const Moments& x) { return deviation(e, x.var); });
    if (!r) return r;
    return Moments{r->mean, varianceOf(e, r->var)};
}

// A varying condition: the means mixed by its probability; s the mean of the branches'.
Result select(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext& c) {
    if (!ops[0].varying() || e.isBoolType(inst.type))
        return blcRules().core.at(inst.opcode).emit(e, inst, ops, c);
    const Moments mixture =
        e.callPerComponent("blc_mixture", inst.type,
                           {ops[0].mean, ops[1].mean, e.constant(inst.type, 0.0F), ops[2].mean,
                            e.constant(inst.type, 0.0F)});
    return Moments{mixture.mean, meanDeviationVariance(e, inst.type, {ops[1], ops[2]})};
}

Result compare(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    const Id spread = e.add(deviation(e, ops[0].var), deviation(e, ops[1].var));
    return orderingProbability(e, inst, ops, spread);
}

Result fma(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    return keptWithDeviation(e, inst,
                             e.add(productDeviation(e, ops[0], ops[1]), deviation(e, ops[2].var)));
}

// mix(a, b, t) = a (1 - t) + b t.
Result mix(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    const Moments rest{e.sub(e.constant(inst.type, 1.0F), ops[2].mean), ops[2].var};
    return keptWithDeviation(
        e, inst, e.add(productDeviation(e, ops[0], rest), productDeviation(e, ops[1], ops[2])));
}

// min and max: the mean of Clark's formula.
Result extremum(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext& c) {
    const Result r = blcRules().glsl.at(inst.operandWord(1)).emit(e, inst, ops, c);
    return Moments{r->mean, meanDeviationVariance(e, inst.type, ops)};
}

// Evaluated at the means, the variance the mean of the operands' deviations.
Result atMean(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    e.keep(inst);
    return Moments{inst.result, meanDeviationVariance(e, inst.type, ops)};
}

Result length(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    const unsigned n = e.components(e.typeOf(ops[0].mean));
    const Id s = e.scale(sumComponents(e, deviation(e, ops[0].var)), 1.0F / static_cast<float>(n));
    return keptWithDeviation(e, inst, s);
}

Result step(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    const Id spread = e.add(deviation(e, ops[0].var), deviation(e, ops[1].var));
    const Moments p =
        e.callPerComponent("blc_step_moments", inst.type,
                           {e.sub(ops[1].mean, ops[0].mean), e.materialize(spread, inst.type)});
    return Moments{p.mean, meanDeviationVariance(e, inst.type, ops)};
}

// A library function: the mean of its closed form in the yb18 set (§2), the variance of its
// varying argument passed through (the other arguments, bounds and divisors, are deterministic
// or the closed form refuses them).
Result closedFormMean(Emitter& e, const ir::Instruction& inst, const Operands& ops,
                      RuleContext& c) {
    const Result r = yb18Rules().find(inst)->emit(e, inst, ops, c);
    if (!r) return r;
    const auto x =
        std::find_if(ops.begin(), ops.end(), [](const Moments& m) { return m.varying(); });
    return Moments{r->mean, x->var};
}

}  // namespace

const RuleTables& dornRules() {
    static const RuleTables tables = [] {
        // Dorn's s(c a) = |c| sa is blc's rule for the constant factors of degrees and radians.
        RuleTables t = blcRows({}, {GLSLstd450Degrees, GLSLstd450Radians});
        auto arithmetic = [](Handler h) { return Rule{"standard deviations", false, 4, h}; };
        auto library = [](Handler h) { return Rule{"closed-form mean", false, 20, h}; };
        t.core[Op::OpFAdd] = arithmetic(sum);
        t.core[Op::OpFSub] = arithmetic(sum);
        t.core[Op::OpFMul] = arithmetic(product);
        t.core[Op::OpFDiv] = arithmetic(quotient);
        t.core[Op::OpFMod] = library(closedFormMean);
        t.core[Op::OpDot] = arithmetic(dot);
        t.core[Op::OpVectorTimesScalar] = arithmetic(vectorTimesScalar);
        t.core[Op::OpMatrixTimesVector] = arithmetic(matrixVector);
        t.core[Op::OpVectorTimesMatrix] = arithmetic(matrixVector);
        t.core[Op::OpSelect] = arithmetic(select);
        for (const Op op :
             {Op::OpFOrdLessThan, Op::OpFOrdGreaterThan, Op::OpFOrdLessThanEqual,
              Op::OpFOrdGreaterThanEqual, Op::OpFUnordLessThan, Op::OpFUnordGreaterThan,
              Op::OpFUnordLessThanEqual, Op::OpFUnordGreaterThanEqual})
            t.core[op] = library(compare);
        t.glsl[GLSLstd450Fma] = arithmetic(fma);
        t.glsl[GLSLstd450FMix] = arithmetic(mix);
        for (const std::uint32_t f :
             {GLSLstd450Sin, GLSLstd450Cos, GLSLstd450Exp, GLSLstd450FAbs, GLSLstd450FSign,
              GLSLstd450Sqrt, GLSLstd450InverseSqrt, GLSLstd450Fract, GLSLstd450Floor,
              GLSLstd450Exp2, GLSLstd450FClamp, GLSLstd450NClamp, GLSLstd450SmoothStep,
              GLSLstd450Pow})
            t.glsl[f] = library(closedFormMean);
        t.glsl[GLSLstd450Step] = library(step);
        for (const std::uint32_t f :
             {GLSLstd450FMax, GLSLstd450FMin, GLSLstd450NMax, GLSLstd450NMin})
            t.glsl[f] = library(extremum);
        for (const std::uint32_t f :
             {GLSLstd450Log, GLSLstd450Log2, GLSLstd450Atan, GLSLstd450Atan2, GLSLstd450Ceil,
              GLSLstd450Round, GLSLstd450RoundEven})
            t.glsl[f] = arithmetic(atMean);
        t.glsl[GLSLstd450Length] = arithmetic(length);
        t.glsl[GLSLstd450Normalize] = arithmetic(atMean);
        return t;
    }();
    return tables;
}

}  // namespace blc::rules
