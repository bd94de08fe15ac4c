// The mc:N rule set (docs/rules.md §4): each varying instruction is evaluated at N points drawn for
// its operands, and returns the sample mean and variance. The plumbing of §1 (negation, sums,
// composites, products with a deterministic factor) keeps the blc table's exact rules. The
// points are a Latin hypercube: in each operand component the N quantiles (i + 1/2) / N of the
// normal distribution, each component visiting them in its own order, so that components are
// not correlated. Unlike supersampling, every instruction draws afresh: the dependence between
// operands computed from the same input is lost. Points where the instruction is not finite
// are left out: the Gaussian of a bounded operand reaches outside its range.
#include "numeric/gaussian_samples.hpp"
#include "rules/rule_helpers.hpp"
#include "rules/rule_sets.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace blc::rules {
namespace {

using spv::Op;
using Result = std::optional<Moments>;
using Operands = std::vector<Moments>;

// The quantile level of sample i in dimension d: dimension d visits the N strata in the order
// i * g + h (mod N), for a g coprime to N spread by the golden ratio.
float level(unsigned i, unsigned d, unsigned n) {
    const double phi = 0.6180339887498949;
    unsigned g = 1 + static_cast<unsigned>(std::fmod(d * phi, 1.0) * n);
    while (std::gcd(g, n) != 1) ++g;
    const unsigned h = static_cast<unsigned>(std::fmod(d * 0.41421356237309515, 1.0) * n);
    const unsigned stratum = static_cast<unsigned>((std::uint64_t{i} * g + h) % n);
    return static_cast<float>((stratum + 0.5) / n);
}

bool linear(const ir::Instruction& inst, const Operands& ops) {
    switch (inst.opcode) {
        case Op::OpFMul:
        case Op::OpVectorTimesScalar:
        case Op::OpDot: return !(ops[0].varying() && ops[1].varying());
        case Op::OpFDiv: return !ops[1].varying();
        case Op::OpMatrixTimesVector:
        case Op::OpVectorTimesMatrix: return true;  // a varying matrix has no rule
        default: return false;
    }
}

// The operations on bools (LogicalNot is negation's plumbing).
bool isLogical(Op opcode) {
    return opcode == Op::OpLogicalAnd || opcode == Op::OpLogicalOr ||
           opcode == Op::OpLogicalEqual || opcode == Op::OpLogicalNotEqual;
}

Result monteCarlo(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext& c) {
    if (linear(inst, ops)) return blcRules().find(inst)->emit(e, inst, ops, c);
    const bool boolean = e.isBoolType(inst.type);
    const Id type = e.asFloat(inst.type);
    if (!boolean && type != inst.type) {
        c.why = "a varying value of a type other than float or bool";
        return std::nullopt;
    }
    const unsigned n = c.samples;
    const Id one = e.constant(type, 1.0F);
    const Id zero = e.constant(type, 0.0F);
    auto asNumber = [&](Id value) {
        return boolean ? e.op(Op::OpSelect, type, {value, one, zero}) : value;
    };

    // The varying operands: their positions in the instruction, and their standard deviations.
    struct Drawn {
        std::size_t word;
        const Moments* moments;
        bool probability;  // a bool, drawn as u < p
        Id deviation;
    };
    std::vector<Drawn> drawn;
    std::size_t next = 0;
    const std::size_t first = inst.opcode == Op::OpExtInst ? 2 : 0;
    for (std::size_t w = first; w < inst.operands.size(); ++w) {
        if (!inst.operands[w].isId) continue;
        const Moments& m = ops[next++];
        if (!m.varying()) continue;
        // Bool operands are probabilities: a select's condition (and its values, when it selects
        // bools) and the operands of the logical operations.
        const bool probability =
            inst.opcode == Op::OpSelect ? w == 0 || boolean : isLogical(inst.opcode);
        drawn.push_back({w, &m, probability,
                         probability ? 0 : e.ext(GLSLstd450Sqrt, e.typeOf(m.mean), {m.var})});
    }

    // The instruction at the means (bools: at p > 1/2): the sums are taken about it.
    ir::Instruction atMeans = inst;
    for (const Drawn& d : drawn)
        if (d.probability)
            atMeans.operands[d.word].value =
                e.op(Op::OpFOrdGreaterThan, e.asBool(e.typeOf(d.moments->mean)),
                     {d.moments->mean, e.constant(e.typeOf(d.moments->mean), 0.5F)});
    e.keep(atMeans);
    const Id reference = asNumber(inst.result);

    // Samples where the instruction is not finite (outside its domain: the Gaussian reaches
    // where the operand never goes) are left out, and the rest renormalized.
    const Id base = e.op(Op::OpSelect, type, {isFinite(e, reference), reference, zero});
    Id sum = 0;
    Id squares = 0;
    Id count = 0;
    for (unsigned i = 0; i < n; ++i) {
        std::vector<ir::Word> words = inst.operands;
        unsigned dimension = 0;
        std::map<Id, Id> draws;  // an operand used twice (x * x) is drawn once
        for (const Drawn& d : drawn) {
            if (const auto same = draws.find(d.moments->mean); same != draws.end()) {
                words[d.word].value = same->second;
                continue;
            }
            const Id operandType = e.typeOf(d.moments->mean);
            const unsigned components = e.components(operandType);
            std::vector<Id> points;
            for (unsigned k = 0; k < components; ++k) {
                const float u = level(i, dimension++, n);
                points.push_back(e.builder().constantFloat(
                    d.probability ? u : static_cast<float>(numeric::inverseNormalCdf(u))));
            }
            const Id point =
                components == 1 ? points[0] : e.builder().constantComposite(operandType, points);
            if (d.probability) {
                words[d.word].value =
                    e.op(Op::OpFOrdLessThan, e.asBool(operandType), {point, d.moments->mean});
            } else {
                words[d.word].value = e.add(d.moments->mean, e.mul(d.deviation, point));
            }
            draws[d.moments->mean] = words[d.word].value;
        }
        const Id value = asNumber(e.op(inst.opcode, inst.type, words));
        const Id valid = isFinite(e, value);
        const Id offset = e.op(Op::OpSelect, type, {valid, e.sub(value, base), zero});
        sum = e.add(sum, offset);
        squares = e.add(squares, e.square(offset));
        count = e.add(count, e.op(Op::OpSelect, type, {valid, one, zero}));
    }
    const Moments rule = fromSampleSums(e, type, base, reference, sum, squares, count);
    std::vector<Id> vars;
    for (const Moments& m : ops) vars.push_back(m.var);
    return exactAtZero(e, reference, rule, vars);
}

}  // namespace

const RuleTables& monteCarloRules() {
    static const RuleTables tables = [] {
        RuleTables t = blcRules();
        const Rule sampled{"Monte Carlo", false, 4, monteCarlo};  // the cost per sample
        // The plumbing keeps blc's rows, as do the integer rows, which go through this table's
        // float rows (integer_rules.hpp).
        const std::initializer_list<Op> plumbing = {Op::OpFNegate,
                                                    Op::OpFAdd,
                                                    Op::OpFSub,
                                                    Op::OpCompositeConstruct,
                                                    Op::OpCompositeExtract,
                                                    Op::OpCompositeInsert,
                                                    Op::OpVectorShuffle,
                                                    Op::OpLogicalNot,
                                                    Op::OpIAdd,
                                                    Op::OpISub,
                                                    Op::OpIMul,
                                                    Op::OpSNegate,
                                                    Op::OpSMod,
                                                    Op::OpUMod,
                                                    Op::OpSLessThan,
                                                    Op::OpSLessThanEqual,
                                                    Op::OpSGreaterThan,
                                                    Op::OpSGreaterThanEqual,
                                                    Op::OpULessThan,
                                                    Op::OpULessThanEqual,
                                                    Op::OpUGreaterThan,
                                                    Op::OpUGreaterThanEqual,
                                                    Op::OpIEqual,
                                                    Op::OpINotEqual,
                                                    Op::OpConvertFToS,
                                                    Op::OpConvertFToU,
                                                    Op::OpConvertSToF,
                                                    Op::OpConvertUToF};
        for (auto& [op, rule] : t.core)
            if (std::find(plumbing.begin(), plumbing.end(), op) == plumbing.end()) rule = sampled;
        for (auto& [instruction, rule] : t.glsl) rule = sampled;
        return t;
    }();
    return tables;
}

}  // namespace blc::rules
