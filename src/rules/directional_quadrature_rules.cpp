// The gh:K rule set (docs/rules.md, "Quadrature along the input"): a varying instruction's value
// as the function of the smoothed input that the code before it computes, integrated by K-point
// Gauss-Hermite quadrature along the one direction of the input in which its operands vary most.
// Where the pattern is locally one-dimensional (rings, stripes, a specular highlight of ripples)
// that is the whole integral, however far the value's law is from a Gaussian; the other
// direction is taken at the mean. The quadrature is taken where a value leaves the code under
// the set (read under another set, or a result), on the code from the input to it, evaluated
// again at each of the K points; within, blc's rules give the moments and linear parts that
// the direction is found from.
#include "numeric/gauss_hermite.hpp"
#include "rules/rule_helpers.hpp"
#include "rules/rule_sets.hpp"

#include <cmath>
#include <map>
#include <string>

namespace blc::rules {
namespace {

using spv::Op;
using Result = std::optional<Moments>;
using Operands = std::vector<Moments>;

// The code that computes values of the original entry from the smoothed input, evaluated
// again at the input mean + xi (xi per input component, in standard deviations): an input
// component's load becomes its mean plus its linear part at xi, a deterministic value stays as
// it is, and every other varying value is its instruction again on the operands' new values.
class Cone {
public:
    Cone(Emitter& e, const Values& values, std::vector<Id> xi)
        : e_(e), values_(values), xi_(std::move(xi)) {}

    // The value of `root`, itself evaluated again whatever its moments (they are being computed);
    // `asRoot` defines it with root's own id (a decoration may name it).
    Id at(Id root, bool asRoot = false) {
        // Depth first without recursion: an unrolled loop's cone is thousands of values deep.
        std::vector<std::pair<Id, bool>> stack = {{root, false}};
        while (!stack.empty()) {
            const auto [value, operandsDone] = stack.back();
            stack.pop_back();
            if (done_.count(value) != 0) continue;
            const Moments m = values_.moments(value);
            const ir::Instruction* def = values_.definition(value);
            if (!m.varying() && value != root) {
                done_[value] = m.mean;
            } else if (def == nullptr || (def->opcode == Op::OpLoad && value != root)) {
                done_[value] = leaf(m);
            } else if (!operandsDone) {
                stack.push_back({value, true});
                for (const std::size_t i : idOperands(*def))
                    if (done_.count(def->operands[i].value) == 0)
                        stack.push_back({def->operands[i].value, false});
            } else {
                ir::Instruction copy = *def;
                for (const std::size_t i : idOperands(*def))
                    copy.operands[i].value = done_.at(def->operands[i].value);
                if (value == root && asRoot) {
                    e_.keep(copy);
                } else {
                    copy.result = e_.op(copy.opcode, copy.type, copy.operands);
                    e_.decorations().copy(value, copy.result);  // NoContraction under --exact
                }
                done_[value] = copy.result;
            }
        }
        return done_.at(root);
    }

private:
    static std::vector<std::size_t> idOperands(const ir::Instruction& inst) {
        std::vector<std::size_t> ids;
        const std::size_t first = inst.opcode == Op::OpExtInst ? 2 : 0;
        for (std::size_t i = first; i < inst.operands.size(); ++i)
            if (inst.operands[i].isId) ids.push_back(i);
        return ids;
    }

    // An input component (or a value read from outside the entry): mean + g . xi.
    Id leaf(const Moments& m) {
        Id value = m.mean;
        for (std::size_t j = 0; j < xi_.size() && j < m.linear.size(); ++j)
            value = e_.add(value, timesScalar(e_, m.linear[j], xi_[j]));
        return value;
    }

    Emitter& e_;
    const Values& values_;
    std::vector<Id> xi_;
    std::map<Id, Id> done_;
};

// The unit direction, in standard deviations of the input's k components (k = 1 or 2), of the
// operands' largest variance through their linear parts: the principal axis of
// sum g g^T over the operands' components. For k = 2 with M = [[a, b], [b, c]], the axis at
// the angle theta with tan 2 theta = 2b / (a - c), from the half-angle formulas; where nothing
// varies through the input, the first axis.
std::vector<Id> principalDirection(Emitter& e, const Operands& ops, unsigned k) {
    const Id f = e.floatType();
    if (k == 1) return {e.constant(f, 1.0F)};
    Id a = 0;
    Id b = 0;
    Id c = 0;
    for (const Moments& m : ops) {
        if (!m.varying() || m.linear.empty()) continue;
        const Id g0 = m.linear[0];
        const Id g1 = m.linear.size() > 1 ? m.linear[1] : 0;
        a = e.add(a, dotOf(e, g0, g0));
        b = e.add(b, dotOf(e, g0, g1));
        c = e.add(c, dotOf(e, g1, g1));
    }
    const Id zero = e.constant(f, 0.0F);
    const Id x = e.materialize(e.sub(a, c), f);  // (cos 2 theta, sin 2 theta) times r
    const Id y = e.materialize(e.scale(b, 2.0F), f);
    const Id r = e.ext(GLSLstd450Length, f, {e.construct(e.floatVector(2), {x, y})});
    const Id bool_ = e.builder().typeBool();
    const Id none = e.op(Op::OpFOrdEqual, bool_, {r, zero});
    const Id cos2 = e.op(Op::OpSelect, f, {none, e.constant(f, 1.0F), e.op(Op::OpFDiv, f, {x, r})});
    const Id half = e.constant(f, 0.5F);
    const Id cosine =
        e.ext(GLSLstd450Sqrt, f,
              {e.ext(GLSLstd450FMax, f, {e.mul(half, e.add(e.constant(f, 1.0F), cos2)), zero})});
    const Id sine =
        e.ext(GLSLstd450Sqrt, f,
              {e.ext(GLSLstd450FMax, f, {e.mul(half, e.sub(e.constant(f, 1.0F), cos2)), zero})});
    const Id negative = e.op(Op::OpFOrdLessThan, bool_, {y, zero});
    return {cosine, e.op(Op::OpSelect, f, {negative, e.op(Op::OpFNegate, f, {sine}), sine})};
}

Result directionalQuadrature(Emitter& e, const ir::Instruction& inst, const Operands& ops,
                             RuleContext& c) {
    // Within the set's code, and on the instructions an integer rule builds on its float twins
    // (which have no original), blc's rules.
    const ir::Instruction* original =
        c.values != nullptr ? c.values->definition(inst.result) : nullptr;
    if (original == nullptr || !c.values->leavesItsSet(inst.result))
        return blcRules().find(inst)->emit(e, inst, ops, c);
    const unsigned k = c.values->inputComponents();
    if (k == 0 || k > 2) {
        c.why = "a value of a smoothed input of " + std::to_string(k) +
                " components (gh:K integrates along a direction of one or two; use blc or mc:N)";
        return std::nullopt;
    }
    const Id type = e.asFloat(inst.type);
    const bool boolean = e.isBoolType(original->type);
    const bool integer = e.isIntType(e.componentType(original->type));
    if (!boolean && !integer && type != original->type) {
        c.why = "a varying value of a type other than float, integer or bool";
        return std::nullopt;
    }
    const Id one = e.constant(type, 1.0F);
    const Id zero = e.constant(type, 0.0F);
    // The original's value as a float: a bool as 0 or 1, an integer converted.
    auto asNumber = [&](Id value) {
        if (boolean) return e.op(Op::OpSelect, type, {value, one, zero});
        if (integer)
            return e.op(e.isSignedIntType(e.componentType(original->type)) ? Op::OpConvertSToF
                                                                           : Op::OpConvertUToF,
                        type, {value});
        return value;
    };

    const std::vector<Id> direction = principalDirection(e, ops, k);
    const std::vector<numeric::QuadratureNode> nodes = numeric::gaussHermite(c.samples);
    std::vector<Id> values;
    for (const numeric::QuadratureNode& node : nodes) {
        std::vector<Id> xi;
        for (const Id d : direction)
            xi.push_back(e.mul(e.constant(e.floatType(), static_cast<float>(node.point)), d));
        Cone cone(e, *c.values, xi);
        values.push_back(asNumber(cone.at(inst.result, values.size() == nodes.size() / 2)));
    }
    // Sums about the value at the middle node, so that a small spread about a large value does
    // not cancel; nodes where the value is not finite are left out and the weights renormalized
    // (the input reaches where the code divides by 0).
    const Id centre = values[values.size() / 2];
    const Id base = e.op(Op::OpSelect, type, {isFinite(e, centre), centre, zero});
    Id sum = 0;
    Id squares = 0;
    Id total = 0;
    Id along = 0;  // sum w t (f - base): the covariance with the input along the direction
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const Id valid = isFinite(e, values[i]);
        const Id weight =
            e.op(Op::OpSelect, type,
                 {valid, e.constant(type, static_cast<float>(nodes[i].weight)), zero});
        const Id offset = e.op(Op::OpSelect, type, {valid, e.sub(values[i], base), zero});
        const Id weighted = e.mul(weight, offset);
        sum = e.add(sum, weighted);
        squares = e.add(squares, e.mul(weighted, offset));
        total = e.add(total, weight);
        if (nodes[i].point != 0.0)
            along = e.add(along, e.scale(weighted, static_cast<float>(nodes[i].point)));
    }
    Moments rule = fromSampleSums(e, type, base, base, sum, squares, total);
    if (c.correlated) {
        // Cov(f, xi_j) = E[f t] d_j: the value varies with the input along the direction only.
        const Id mass = e.ext(GLSLstd450FMax, type, {total, e.constant(type, 1e-30F)});
        const Id slope = e.op(Op::OpFDiv, type, {e.materialize(along, type), mass});
        rule.linear.assign(k, 0);
        for (unsigned j = 0; j < k; ++j) rule.linear[j] = timesScalar(e, slope, direction[j]);
    }
    // At zero variance every node is the input's mean, each leaf being its mean plus 0: the
    // middle node's value, which holds the instruction's own id, is then the original's.
    std::vector<Id> vars;
    for (const Moments& m : ops) vars.push_back(m.var);
    return exactAtZero(e, centre, rule, vars);
}

}  // namespace

const RuleTables& directionalQuadratureRules() {
    static const RuleTables tables = [] {
        RuleTables t = blcRules();
        const Rule quadrature{"Gauss-Hermite quadrature along the input", false, 40,
                              directionalQuadrature};
        for (auto& [op, rule] : t.core) rule = quadrature;
        for (auto& [instruction, rule] : t.glsl) rule = quadrature;
        return t;
    }();
    return tables;
}

}  // namespace blc::rules
