// Rule #3 (docs/rules.md §5): for g(X) = f_n(... f_1(X)), E[g] ~ d0 + d1 E[t] + d2 E[t^2] / 2 and
// Var[g] ~ Var[d1 t + d2 t^2 / 2] with t = X - m, d_k = g^(k)(m), and E[t^k] the moments of
// N(m, v) confined to X's range (blc_truncated_central_moments). The supplement's listing drops
// the 1/2 and writes +0.5 for +0.5 v in one branch; this follows the derivation. The variance
// keeps the t^3 and t^4 terms of the square, which makes it exact for quadratics.
#include "rules/taylor_rule.hpp"

#include "rules/glsl_functions.hpp"
#include "rules/rule_helpers.hpp"

#include <spirv/unified1/GLSL.std.450.h>

#include <cmath>
#include <map>
#include <set>

namespace blc::rules {
namespace {

using spv::Op;

// A value of the expression and its first two derivatives in X; 0 stands for an exact zero.
struct Jet {
    Id value = 0;
    Id d1 = 0;
    Id d2 = 0;
};

// Whether the Taylor rule differentiates through `inst`: arithmetic, fma, and the functions
// whose record has derivatives.
bool knownDerivatives(const ir::Instruction& inst) {
    switch (inst.opcode) {
        case Op::OpFAdd:
        case Op::OpFSub:
        case Op::OpFMul:
        case Op::OpFDiv:
        case Op::OpFNegate:
        case Op::OpCopyObject: return true;
        case Op::OpExtInst: {
            const GlslFunction* f = glslFunction(inst);
            return inst.operandWord(1) == GLSLstd450Fma || (f != nullptr && f->derivatives);
        }
        default: return false;
    }
}

class Expansion {
public:
    Expansion(Emitter& e, const Values& values) : e_(e), values_(values), f_(e.floatType()) {}

    // Whether the expression that `root` ends is one of a single varying scalar.
    bool applies(Id root) {
        root_ = root;  // varying, though its moments are what is being computed
        std::set<Id> leaves;
        std::set<Id> seen;
        collectLeaves(root, leaves, seen);
        if (leaves.size() != 1 || e_.typeOf(values_.moments(*leaves.begin()).mean) != f_)
            return false;
        leaf_ = *leaves.begin();
        return true;
    }

    // Its moments, once it applies; `root` itself must be kept (at its operands' means: the
    // value at zero variance).
    Moments emit(Id root) {
        const Moments x = values_.moments(leaf_);
        const analysis::Interval range = values_.range(leaf_);
        // The expansion point: X's mean, within X's range even where rounding put it outside.
        point_ = e_.ext(GLSLstd450FClamp, f_,
                        {x.mean, e_.constant(f_, static_cast<float>(range.lo)),
                         e_.constant(f_, static_cast<float>(range.hi))});
        const Jet g = jet(root);
        const Id t = e_.call("blc_truncated_central_moments", e_.floatVector(4),
                             {x.mean, x.var, e_.constant(f_, static_cast<float>(range.lo)),
                              e_.constant(f_, static_cast<float>(range.hi))});
        const Id t1 = e_.extract(t, 0);
        const Id t2 = e_.extract(t, 1);
        const Id half = e_.scale(g.d2, 0.5F);
        const Id shift = e_.add(e_.mul(g.d1, t1), e_.mul(half, t2));  // E[p], p = d1 t + d2 t^2 / 2
        const Id square =
            e_.add(e_.add(e_.mul(e_.square(g.d1), t2),
                          e_.mul(e_.scale(e_.mul(g.d1, half), 2.0F), e_.extract(t, 2))),
                   e_.mul(e_.square(half), e_.extract(t, 3)));
        // The polynomial leaves the expression's range where the expansion is poor: kept to it,
        // and to the largest variance a value in [lo, hi] can have, (hi - lo)^2 / 4.
        const analysis::Interval within = values_.range(root);
        const double width = within.empty() ? INFINITY : within.hi - within.lo;
        const auto widest = static_cast<float>(0.25 * width * width);
        const Id var = e_.ext(GLSLstd450FClamp, f_,
                              {e_.materialize(e_.sub(square, e_.square(shift)), f_),
                               e_.constant(f_, 0.0F), e_.constant(f_, widest)});
        const Id mean = e_.ext(GLSLstd450FClamp, f_,
                               {e_.materialize(e_.add(g.value, shift), f_),
                                e_.constant(f_, static_cast<float>(within.lo)),
                                e_.constant(f_, static_cast<float>(within.hi))});
        // Where the derivatives overflow (log x near 0, say), the value at the mean.
        const Id infinity = e_.constant(f_, INFINITY);
        const Id bool_ = e_.builder().typeBool();
        const Id finite =
            e_.op(Op::OpLogicalAnd, bool_,
                  {e_.op(Op::OpFOrdLessThan, bool_, {e_.ext(GLSLstd450FAbs, f_, {mean}), infinity}),
                   e_.op(Op::OpFOrdLessThan, bool_, {var, infinity})});
        const Moments expansion{e_.op(Op::OpSelect, f_, {finite, mean, g.value}),
                                e_.op(Op::OpSelect, f_, {finite, var, e_.constant(f_, 0.0F)})};
        return exactAtZero(e_, root, expansion, {x.var});
    }

private:
    bool interior(Id value) const {
        const ir::Instruction* def = values_.definition(value);
        if (def == nullptr || def->type != f_ || !knownDerivatives(*def) ||
            (value != root_ && !values_.moments(value).varying()))
            return false;
        const RuleSet set = values_.setFor(*def);
        if (set.kind != RuleSet::Kind::Li20 || set.clamped != RuleSet::Clamped::Taylor)
            return false;
        // pow's exponent must be deterministic
        return def->opcode != Op::OpExtInst || def->operandWord(1) != GLSLstd450Pow ||
               !values_.moments(argument(*def, 1)).varying();
    }

    static std::vector<Id> idOperands(const ir::Instruction& inst) {
        std::vector<Id> ids;
        const std::size_t first = inst.opcode == Op::OpExtInst ? 2 : 0;
        for (std::size_t i = first; i < inst.operands.size(); ++i)
            if (inst.operands[i].isId) ids.push_back(inst.operands[i].value);
        return ids;
    }

    void collectLeaves(Id value, std::set<Id>& leaves, std::set<Id>& seen) const {
        if (!seen.insert(value).second) return;
        for (const Id operand : idOperands(*values_.definition(value))) {
            if (interior(operand))
                collectLeaves(operand, leaves, seen);
            else if (values_.moments(operand).varying())
                leaves.insert(operand);
        }
    }

    Id divide(Id a, Id b) { return a == 0 ? 0 : e_.op(Op::OpFDiv, f_, {a, b}); }

    // f(u) from f(u), f'(u), f''(u) by the chain rule.
    static Jet chain(Emitter& e, const Jet& u, Id f, Id f1, Id f2) {
        return {f, e.mul(f1, u.d1), e.add(e.mul(f2, e.square(u.d1)), e.mul(f1, u.d2))};
    }

    Jet jet(Id value) {
        if (value == leaf_) return {point_, e_.constant(f_, 1.0F), 0};
        if (!interior(value)) return {values_.moments(value).mean, 0, 0};
        if (const auto known = jets_.find(value); known != jets_.end()) return known->second;
        const ir::Instruction& def = *values_.definition(value);
        std::vector<Jet> in;
        ir::Instruction copy = def;
        const std::size_t first = def.opcode == Op::OpExtInst ? 2 : 0;
        for (std::size_t i = first; i < copy.operands.size(); ++i)
            if (copy.operands[i].isId) {
                in.push_back(jet(copy.operands[i].value));
                copy.operands[i].value = in.back().value;
            }
        const Id y = e_.op(copy.opcode, f_, copy.operands);
        Jet out = derivatives(def, in, y);
        jets_[value] = out;
        return out;
    }

    // The derivatives of a b (with the value y).
    Jet product(const Jet& a, const Jet& b, Id y) {
        return {y, e_.add(e_.mul(a.d1, b.value), e_.mul(a.value, b.d1)),
                e_.add(e_.add(e_.mul(a.d2, b.value), e_.scale(e_.mul(a.d1, b.d1), 2.0F)),
                       e_.mul(a.value, b.d2))};
    }

    Jet derivatives(const ir::Instruction& def, const std::vector<Jet>& in, Id y) {
        Emitter& e = e_;
        const Jet& a = in[0];
        switch (def.opcode) {
            case Op::OpCopyObject: return {y, a.d1, a.d2};
            case Op::OpFNegate: return {y, e.sub(0, a.d1), e.sub(0, a.d2)};
            case Op::OpFAdd: return {y, e.add(a.d1, in[1].d1), e.add(a.d2, in[1].d2)};
            case Op::OpFSub: return {y, e.sub(a.d1, in[1].d1), e.sub(a.d2, in[1].d2)};
            case Op::OpFMul: return product(a, in[1], y);
            case Op::OpFDiv: {  // q = a / b: q' = (a' - q b') / b, q'' = (a'' - 2 q' b' - q b'') /
                                // b
                const Jet& b = in[1];
                const Id d1 = divide(e.sub(a.d1, e.mul(y, b.d1)), b.value);
                const Id d2 = divide(
                    e.sub(e.sub(a.d2, e.scale(e.mul(d1, b.d1), 2.0F)), e.mul(y, b.d2)), b.value);
                return {y, d1, d2};
            }
            default: break;
        }
        if (def.operandWord(1) == GLSLstd450Fma) {  // a b + c
            const Jet ab = product(a, in[1], y);
            return {y, e.add(ab.d1, in[2].d1), e.add(ab.d2, in[2].d2)};
        }
        const Derivatives& f = glslFunction(def)->derivatives;
        const Id q = in.size() > 1 ? in[1].value : 0;  // pow's exponent
        const Id f1 = f.first(e, f_, a.value, y, q);
        return chain(e, a, y, f1, f.second(e, f_, a.value, y, q, f1));
    }

    Emitter& e_;
    const Values& values_;
    const Id f_;
    Id root_ = 0;
    Id leaf_ = 0;
    Id point_ = 0;
    std::map<Id, Jet> jets_;
};

std::optional<Moments> taylorOrRuleOne(Emitter& e, const ir::Instruction& inst,
                                       const std::vector<Moments>& operands, RuleContext& context) {
    if (context.values != nullptr && inst.type == e.floatType()) {
        Expansion expansion(e, *context.values);
        if (expansion.applies(inst.result)) {
            e.keep(inst);
            return expansion.emit(inst.result);
        }
    }
    return blcRules().find(inst)->emit(e, inst, operands, context);  // Rule #1, as li20
}

}  // namespace

RuleTables withTaylorExpansion(RuleTables base) {
    const char* name = "Taylor expansion of the expression (Rule #3), else Rule #1";
    for (const Op op : {Op::OpFAdd, Op::OpFSub, Op::OpFMul, Op::OpFDiv, Op::OpFNegate})
        base.core[op] = {name, false, 40, taylorOrRuleOne};
    base.glsl[GLSLstd450Fma] = {name, false, 40, taylorOrRuleOne};
    for (const auto& [f, record] : glslFunctions())
        if (record.derivatives) base.glsl[f] = {name, false, 40, taylorOrRuleOne};
    return base;
}

}  // namespace blc::rules
