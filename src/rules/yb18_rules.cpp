// The yb18 rule set: Yang & Barnes 2018's adaptive Gaussian (docs/rules.md §2), as the blc table
// with these differences:
// - fract, floor and mod through a tent kernel of the Gaussian's variance, not exactly;
// - select(c, a, b) as c a + (1 - c) b by the product rule, not as a mixture;
// - clamp as min(max()) and smoothstep as a cubic of that clamp, each intermediate taken as
//   Gaussian;
// - exp always log-normal, sin always the Gaussian closed form and pow always the box kernel
//   (blc takes the truncated Gaussian on a bounded range);
// - no rule for log or atan2, which the paper cannot smooth, nor for log2, atan, ceil, round,
//   roundEven and the geometric functions (cross, distance, faceforward, reflect, refract).
// Where the paper's reference code is wrong, the paper's intent is implemented: min and max keep
// Clark's sigma phi term, and the floor's second moment uses E[x^2] = m^2 + v.
#include "rules/rule_helpers.hpp"
#include "rules/rule_sets.hpp"
#include "rules/runtime_names.hpp"

namespace blc::rules {
namespace {

using spv::Op;
using Result = std::optional<Moments>;
using Operands = std::vector<Moments>;

constexpr char kTentFract[] = "blc_yb18_fract_moments";
constexpr char kTentFloor[] = "blc_yb18_floor_moments";
constexpr char kTwiceClamped[] = "blc_yb18_clamp_moments";
constexpr char kCubicOfClamp[] = "blc_yb18_smoothstep_moments";

// c a + (1 - c) b with the condition a value of its own, independent of a and b.
Result select(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext& c) {
    const Moments& condition = ops[0];
    if (!condition.varying() || e.isBoolType(inst.type))
        return blcRules().core.at(inst.opcode).emit(e, inst, ops, c);
    return e.callPerComponent("blc_yb18_select_moments", inst.type,
                              {condition.mean, ops[1].mean, e.materialize(ops[1].var, inst.type),
                               ops[2].mean, e.materialize(ops[2].var, inst.type)});
}

}  // namespace

const RuleTables& yb18Rules() {
    static const RuleTables tables = [] {
        // blc's rows where Yang & Barnes' closed forms are the same: sums, products and linear
        // maps of independent operands, comparisons, cos, exp2, abs, sign, sqrt, max and min,
        // mix, length, step. Theirs has none for log, log2, atan, atan2, ceil, round, roundEven,
        // cross, distance, faceforward, reflect or refract.
        RuleTables t =
            blcRows({Op::OpFAdd, Op::OpFSub, Op::OpFMul, Op::OpFDiv, Op::OpDot,
                     Op::OpVectorTimesScalar, Op::OpMatrixTimesVector, Op::OpVectorTimesMatrix,
                     Op::OpFOrdLessThan, Op::OpFOrdGreaterThan, Op::OpFOrdLessThanEqual,
                     Op::OpFOrdGreaterThanEqual, Op::OpFUnordLessThan, Op::OpFUnordGreaterThan,
                     Op::OpFUnordLessThanEqual, Op::OpFUnordGreaterThanEqual},
                    {GLSLstd450Cos, GLSLstd450Exp2, GLSLstd450FAbs, GLSLstd450FSign, GLSLstd450Sqrt,
                     GLSLstd450InverseSqrt, GLSLstd450FMax, GLSLstd450FMin, GLSLstd450NMax,
                     GLSLstd450NMin, GLSLstd450FMix, GLSLstd450Fma, GLSLstd450Length,
                     GLSLstd450Normalize, GLSLstd450Step, GLSLstd450Degrees, GLSLstd450Radians});
        t.core[Op::OpFMod] = {"tent kernel", false, 50, modulo<kTentFract>};
        t.core[Op::OpSelect] = {"product rule", false, 10, select};
        t.glsl[GLSLstd450Fract] = {"tent kernel", false, 40, unary<kTentFract>};
        t.glsl[GLSLstd450Floor] = {"tent kernel", false, 40, unary<kTentFloor>};
        t.glsl[GLSLstd450FClamp] = {"Clark's maximum twice", false, 60, clamp<kTwiceClamped>};
        t.glsl[GLSLstd450NClamp] = t.glsl[GLSLstd450FClamp];
        t.glsl[GLSLstd450SmoothStep] = {"Gaussian cubic of the clamp", false, 90,
                                        smoothstep<kCubicOfClamp>};
        t.glsl[GLSLstd450Exp] = {"log-normal", true, 8, unary<kExp>};  // on the whole line
        t.glsl[GLSLstd450Sin] = {"Gaussian closed form", true, 12, unary<kSin>};
        t.glsl[GLSLstd450Pow] = {"box kernel", false, 20, power<nullptr>};
        return t;
    }();
    return tables;
}

}  // namespace blc::rules
