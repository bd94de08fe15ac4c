// Integers computed from varying values (docs/rules.md §1): an integer's moments are carried as
// floats, as a bool's probability is, and an integer instruction is taken as the float
// instruction on the same values, by its rule in the instruction's set. Comparisons and
// equality know that the values are integers; a conversion to int takes an integer-valued float.
#include "rules/integer_rules.hpp"

#include "rules/rule_helpers.hpp"

#include <cmath>
#include <limits>
#include <map>

namespace blc::rules {

using ir::Id;
using spv::Op;

namespace {

// The float instruction that computes an integer instruction's value on integers held in floats.
const std::map<Op, Op> kFloatArithmetic = {
    {Op::OpIAdd, Op::OpFAdd},       {Op::OpISub, Op::OpFSub}, {Op::OpIMul, Op::OpFMul},
    {Op::OpSNegate, Op::OpFNegate}, {Op::OpSMod, Op::OpFMod}, {Op::OpUMod, Op::OpFMod},
};

// `inst` (on floats already) through the rule of its set.
std::optional<Moments> bySetRule(Emitter& e, const ir::Instruction& inst,
                                 const std::vector<Moments>& operands, RuleContext& context) {
    const RuleSet set = context.values != nullptr ? context.values->setFor(inst) : RuleSet{};
    const Rule* rule = findRule(set, inst);
    if (rule == nullptr) return std::nullopt;
    return rule->emit(e, inst, operands, context);
}

bool lessThan(Op op) {
    return op == Op::OpSLessThan || op == Op::OpULessThan || op == Op::OpSLessThanEqual ||
           op == Op::OpULessThanEqual;
}
bool orEqual(Op op) {
    return op == Op::OpSLessThanEqual || op == Op::OpULessThanEqual ||
           op == Op::OpSGreaterThanEqual || op == Op::OpUGreaterThanEqual;
}

// The float comparison `op` of a + shift with b, by the set's rule (with a fresh result id where
// one instruction takes two).
std::optional<Moments> compared(Emitter& e, const ir::Instruction& inst,
                                const std::vector<Moments>& operands, RuleContext& context, Op op,
                                float shift, bool fresh) {
    ir::Instruction comparison = inst;
    comparison.opcode = op;
    if (fresh) comparison.result = e.builder().freshId();
    std::vector<Moments> shifted = operands;
    shifted[0].mean = e.add(operands[0].mean, e.constant(e.typeOf(operands[0].mean), shift));
    comparison.operands[0].value = shifted[0].mean;
    return bySetRule(e, comparison, shifted, context);
}

// Why an integer add, subtract or multiply cannot be carried in floats, "" if it can. Floats
// hold integers exactly up to 2^24: a constant beyond that is not exact, and a product by a
// constant of 2^16 or more (a hash's multiplier) leaves them, and wraps around 2^32 in the
// integer instruction, unless the range analysis bounds the other factor.
std::string beyondFloats(Emitter& e, const ir::Instruction& original, const RuleContext& context) {
    constexpr double kExact = 16777216.0;  // 2^24
    constexpr double kLargeFactor = 65536.0;
    for (std::size_t i = 0; i < original.operands.size() && i < 2; ++i) {
        const ir::Instruction* c = e.builder().findGlobal(original.operands[i].value);
        if (c == nullptr || c->opcode != Op::OpConstant) continue;
        const double value = e.isSignedIntType(c->type)
                                 ? double(static_cast<std::int32_t>(c->operandWord(0)))
                                 : double(c->operandWord(0));
        const double other =
            context.ranges.size() == 2
                ? std::max(std::fabs(context.ranges[1 - i].lo), std::fabs(context.ranges[1 - i].hi))
                : INFINITY;
        const bool product = original.opcode == Op::OpIMul;
        const std::string written = std::to_string(static_cast<long long>(value));
        if (std::fabs(value) >= kExact)
            return std::string(product                         ? "'*'"
                               : original.opcode == Op::OpISub ? "'-'"
                               : original.opcode == Op::OpIAdd ? "'+'"
                                                               : "'%'") +
                   " on integers with the constant " + written +
                   ", beyond 2^24, below which integers carried as floats are exact (a hash's "
                   "arithmetic wraps around 2^32)";
        if (product && std::fabs(value) >= kLargeFactor && other * std::fabs(value) >= kExact)
            return "'*' on integers by " + written +
                   ", whose product can pass 2^24, where integers carried as floats stop being "
                   "exact (a hash's product wraps around 2^32)";
    }
    return "";
}

}  // namespace

Id nearestInteger(Emitter& e, Id mean, Id type) {
    const Op convert = e.isSignedIntType(type) ? Op::OpConvertFToS : Op::OpConvertFToU;
    return e.op(convert, type, {e.ext(GLSLstd450RoundEven, e.typeOf(mean), {mean})});
}

void toFloatTwin(Emitter& e, ir::Instruction& inst, std::vector<Moments>& operands) {
    bool integral = e.isIntType(inst.type);
    for (const Moments& m : operands) integral = integral || e.isIntType(e.typeOf(m.mean));
    if (!integral) return;
    // The ids among the operand words, in order: those that `operands` describes.
    std::size_t next = 0;
    const std::size_t first = inst.opcode == Op::OpExtInst ? 2 : 0;
    for (std::size_t i = first; i < inst.operands.size() && next < operands.size(); ++i) {
        ir::Word& w = inst.operands[i];
        if (!w.isId) continue;
        Moments& m = operands[next++];
        const Id type = e.typeOf(m.mean);
        if (e.isIntType(type)) {
            const Op convert = e.isSignedIntType(type) ? Op::OpConvertSToF : Op::OpConvertUToF;
            m.mean = e.op(convert, e.asFloat(type), {m.mean});
        }
        w.value = m.mean;
    }
    if (e.isIntType(inst.type)) inst.type = e.asFloat(inst.type);
}

std::optional<Moments> integerArithmetic(Emitter& e, const ir::Instruction& inst,
                                         const std::vector<Moments>& operands,
                                         RuleContext& context) {
    const Values* values = context.values;
    const ir::Instruction* original = values != nullptr ? values->definition(inst.result) : nullptr;
    if (original != nullptr) {
        context.why = beyondFloats(e, *original, context);
        if (!context.why.empty()) return std::nullopt;
    }
    ir::Instruction twin = inst;
    twin.opcode = kFloatArithmetic.at(inst.opcode);
    context.integral.assign(operands.size(), true);  // mod goes over the integers
    const std::optional<Moments> rule = bySetRule(e, twin, operands, context);
    const bool mod = inst.opcode == Op::OpSMod || inst.opcode == Op::OpUMod;
    if (!rule || !mod || original == nullptr) return rule;
    // At zero variance the integer mod itself on the means (GLSL leaves % of negative values to
    // the implementation; the rule is mod()'s, floored), as a float.
    ir::Instruction exact = *original;
    for (std::size_t i = 0; i < exact.operands.size(); ++i) {
        const Id integer = original->operands[i].value;
        const ir::Instruction* definition = values->definition(integer);
        const Id type = definition != nullptr ? definition->type : e.typeOf(integer);
        exact.operands[i].value = nearestInteger(e, operands[i].mean, type);
    }
    exact.result = e.builder().freshId();
    e.keep(exact);
    const Op toFloat = e.isSignedIntType(exact.type) ? Op::OpConvertSToF : Op::OpConvertUToF;
    const Id value = e.op(toFloat, inst.type, {exact.result});
    std::vector<Id> vars;
    for (const Moments& m : operands) vars.push_back(m.var);
    return exactAtZero(e, value, *rule, vars);
}

namespace {

// The event of an integer comparison of a and b as lo < a - b < hi between half-integers, where
// no integer lies: a < b is a - b < -1/2. A Gaussian of an integer-valued difference is then cut
// halfway between integers (the continuity correction), and at zero variance it decides exactly
// as the integers do.
struct Between {
    double lo, hi;
};
Between eventOf(Op op) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    if (op == Op::OpIEqual || op == Op::OpINotEqual) return {-0.5, 0.5};
    if (lessThan(op)) return {-kInf, orEqual(op) ? 0.5 : -0.5};  // a < b: a - b < -1/2
    return {orEqual(op) ? -0.5 : 0.5, kInf};
}

// The interval of the values the rules give an integer operand. a % c by a positive c is taken
// as the floored mod whatever a's sign (its float twin is mod()), so it lies in [0, c - 1],
// where the range analysis allows either sign for the original: GLSL leaves % of a negative
// operand to the implementation.
analysis::Interval modelledRange(const Values& values, Id operand, analysis::Interval range) {
    const ir::Instruction* def = values.definition(operand);
    if (def == nullptr || (def->opcode != Op::OpSMod && def->opcode != Op::OpUMod)) return range;
    const analysis::Interval divisor = values.range(def->operandWord(1));
    if (divisor.empty() || !(divisor.lo > 0.0)) return range;
    return analysis::intersect(range, {0.0, divisor.hi - 1.0});
}

// Under blc, where the range analysis confines d = a - b to at most three consecutive integers
// k, k + 1, k + 2, d's law is fixed by its mean and variance: with y = d - k, P(y = 2) =
// (E y^2 - E y) / 2 and P(y = 1) = E y - 2 P(y = 2) (on two integers, P(y = 1) = E y). The
// event's probability is then exact for the moments given (a parity's mod 2 is such a d), where
// a Gaussian of them is not. The linear part through beta = Cov(1[event], d) / Var d.
std::optional<Moments> fewIntegers(Emitter& e, const ir::Instruction& inst,
                                   const std::vector<Moments>& operands, const RuleContext& context,
                                   Between event) {
    if (!isBlcSet(inst, context) || context.ranges.size() != 2) return std::nullopt;
    const ir::Instruction* original = context.values->definition(inst.result);
    if (original == nullptr) return std::nullopt;
    const analysis::Interval ra =
        modelledRange(*context.values, original->operandWord(0), context.ranges[0]);
    const analysis::Interval rb =
        modelledRange(*context.values, original->operandWord(1), context.ranges[1]);
    const double k = std::ceil(ra.lo - rb.hi);
    const double last = std::floor(ra.hi - rb.lo);
    if (ra.empty() || rb.empty() || !std::isfinite(k) || !std::isfinite(last) || last < k ||
        last - k > 2.0)
        return std::nullopt;
    const Moments& a = operands[0];
    const Moments& b = operands[1];
    const Id type = e.typeOf(a.mean);
    auto number = [&](double x) { return e.constant(type, static_cast<float>(x)); };
    const Id y = e.sub(e.sub(a.mean, b.mean), number(k));
    const Id v = differenceVariance(e, a, b);
    auto unit = [&](Id p) { return e.ext(GLSLstd450FClamp, type, {p, number(0.0), number(1.0)}); };
    Id p1 = y;
    Id p2 = number(0.0);
    if (last - k == 2.0) {
        p2 = unit(e.scale(e.sub(e.add(e.materialize(v, type), e.square(y)), y), 0.5F));
        p1 = e.sub(y, e.scale(p2, 2.0F));
    }
    p1 = unit(p1);
    const Id p[3] = {unit(e.sub(number(1.0), e.add(p1, p2))), p1, p2};
    Id probability = number(0.0);
    Id withY = number(0.0);  // E[1[event] y]
    for (int j = 0; j <= static_cast<int>(last - k); ++j)
        if (event.lo < k + j && k + j < event.hi) {
            probability = e.add(probability, p[j]);
            if (j > 0) withY = e.add(withY, e.scale(p[j], static_cast<float>(j)));
        }
    Moments r = bernoulli(e, unit(probability));
    const Linear linear = minus(e, a.linear, b.linear);
    if (!linear.empty() && v != 0) {
        const Id spread = e.ext(GLSLstd450FMax, type, {v, number(1e-30)});
        const Id beta = e.op(Op::OpFDiv, type, {e.sub(withY, e.mul(probability, y)), spread});
        r.linear = scaled(e, linear, beta);
    }
    return r;
}

}  // namespace

std::optional<Moments> integerComparison(Emitter& e, const ir::Instruction& inst,
                                         const std::vector<Moments>& operands,
                                         RuleContext& context) {
    const Between event = eventOf(inst.opcode);
    if (auto few = fewIntegers(e, inst, operands, context, event)) return few;
    if (std::isinf(event.lo))  // a - b < hi: a - hi < b
        return compared(e, inst, operands, context, Op::OpFOrdLessThan,
                        static_cast<float>(-event.hi), false);
    return compared(e, inst, operands, context, Op::OpFOrdGreaterThan,
                    static_cast<float>(-event.lo), false);
}

// a == b of integers: P(a - b < 1/2) - P(a - b < -1/2), the mass of the integer 0, exact for
// any law of the difference that the comparisons are.
std::optional<Moments> integerEquality(Emitter& e, const ir::Instruction& inst,
                                       const std::vector<Moments>& operands, RuleContext& context) {
    std::optional<Moments> r = fewIntegers(e, inst, operands, context, eventOf(Op::OpIEqual));
    if (!r) {
        const std::optional<Moments> within =
            compared(e, inst, operands, context, Op::OpFOrdLessThan, -0.5F, true);
        const std::optional<Moments> under =
            compared(e, inst, operands, context, Op::OpFOrdLessThan, 0.5F, true);
        if (!within || !under) return std::nullopt;
        const Id type = e.typeOf(within->mean);
        // Held to [0, 1] against rounding; at zero variance both are 0 or 1, and so is p.
        r = bernoulli(e, e.ext(GLSLstd450FClamp, type,
                               {e.sub(within->mean, under->mean), e.constant(type, 0.0F),
                                e.constant(type, 1.0F)}));
        r->linear = minus(e, within->linear, under->linear);
    }
    if (inst.opcode == Op::OpIEqual) return r;
    const Id type = e.typeOf(r->mean);
    Moments different = bernoulli(e, e.sub(e.constant(type, 1.0F), r->mean));
    different.linear =
        eachCoefficient(r->linear, [&](Id g) { return e.op(Op::OpFNegate, type, {g}); });
    return different;
}

std::optional<Moments> toInteger(Emitter&, const ir::Instruction&,
                                 const std::vector<Moments>& operands, RuleContext& context) {
    if (context.integral.empty() || !context.integral[0]) {
        context.why =
            "int() of a varying value that is not integer-valued (write int(floor(x)), or "
            "int(ceil(x)) where x is negative)";
        return std::nullopt;
    }
    return operands[0];
}

std::optional<Moments> toFloat(Emitter&, const ir::Instruction&,
                               const std::vector<Moments>& operands, RuleContext&) {
    return operands[0];
}

}  // namespace blc::rules
