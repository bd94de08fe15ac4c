#include "analysis/ranges.hpp"

#include <spirv/unified1/GLSL.std.450.h>

#include <algorithm>
#include <cstring>
#include <numbers>
#include <optional>

namespace blc::analysis {
namespace {

using ir::Id;
using spv::Op;

constexpr Interval kAll{};

Interval point(double x) { return {x, x}; }
Interval hull(Interval a, Interval b) { return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)}; }

// Widened by float rounding and the device's approximations of transcendental functions: a
// relative 1e-6. An end at 0 stays: rounding is monotone and 0 a float, so a value whose exact
// result is not negative does not round below 0.
constexpr double kRelative = 1e-6;
Interval rounded(Interval a) {
    if (a.empty()) return a;
    auto out = [](double x, double sign) {
        return std::isfinite(x) ? x + sign * std::abs(x) * kRelative : x;
    };
    return {out(a.lo, -1.0), out(a.hi, 1.0)};
}

// Products of ends, with 0 * inf taken as 0 (the finite side decides).
double product(double a, double b) { return a == 0.0 || b == 0.0 ? 0.0 : a * b; }

Interval add(Interval a, Interval b) { return {a.lo + b.lo, a.hi + b.hi}; }
Interval multiply(Interval a, Interval b) {
    const double p[] = {product(a.lo, b.lo), product(a.lo, b.hi), product(a.hi, b.lo),
                        product(a.hi, b.hi)};
    return {*std::min_element(p, p + 4), *std::max_element(p, p + 4)};
}
Interval square(Interval a) {
    if (a.lo >= 0.0) return {a.lo * a.lo, a.hi * a.hi};
    if (a.hi <= 0.0) return {a.hi * a.hi, a.lo * a.lo};
    return {0.0, std::max(a.lo * a.lo, a.hi * a.hi)};
}
// x (c - x) for x in a: the parabola's values at the ends, and its top c^2 / 4 where a holds c / 2.
Interval parabola(Interval a, double c) {
    auto q = [c](double x) { return std::isfinite(x) ? x * (c - x) : -INFINITY; };
    Interval r = {std::min(q(a.lo), q(a.hi)), std::max(q(a.lo), q(a.hi))};
    if (a.lo <= 0.5 * c && 0.5 * c <= a.hi) r.hi = 0.25 * c * c;
    return r;
}
Interval reciprocal(Interval a) {
    if (a.lo > 0.0 || a.hi < 0.0) return {1.0 / a.hi, 1.0 / a.lo};
    return kAll;
}

class Analysis {
public:
    Analysis(const ir::Module& module, FunctionFactsOf facts) : facts_(facts) {
        for (const ir::Instruction& g : module.section(ir::Section::Global)) {
            if (g.result == 0) continue;
            globals_[g.result] = &g;
            types_[g.result] = g.type;
            const Range r = constantRange(g);
            if (!r.empty()) ranges_[g.result] = r;
        }
    }

    std::unordered_map<Id, Range> run(const ir::Function& function,
                                      const std::unordered_set<Id>& unbounded = {}) {
        for (const ir::Block& block : function.blocks)
            for (const ir::Instruction& inst : block.body)
                if (inst.result != 0 && inst.type != 0) {
                    types_[inst.result] = inst.type;
                    definitions_[inst.result] = &inst;
                    Range r = unbounded.count(inst.result) != 0
                                  ? Range(components(inst.type), Interval{})
                                  : rangeOf(inst);
                    for (Interval& i : r) i = rounded(i);
                    if (isFloat(inst.type) && components(inst.type) > 1) {
                        // |x| bounds every component of x
                        const double n = std::min(lengthOf(inst), lengthOf(r));
                        norms_[inst.result] = n * (1.0 + kRelative);
                        for (Interval& i : r)
                            i = intersect(i, {-norms_[inst.result], norms_[inst.result]});
                    }
                    ranges_[inst.result] = r;
                }
        return ranges_;
    }

private:
    unsigned components(Id type) const {
        const auto t = globals_.find(type);
        if (t == globals_.end()) return 1;
        return t->second->opcode == Op::OpTypeVector ? t->second->operandWord(1) : 1;
    }
    bool isFloat(Id type) const { return isOf(type, Op::OpTypeFloat); }
    bool isInteger(Id type) const { return isOf(type, Op::OpTypeInt); }
    // A scalar of `scalar`'s kind, or a vector of them.
    bool isOf(Id type, Op scalar) const {
        const auto t = globals_.find(type);
        if (t == globals_.end()) return false;
        if (t->second->opcode == Op::OpTypeVector) return isOf(t->second->operandWord(0), scalar);
        return t->second->opcode == scalar;
    }

    Range constantRange(const ir::Instruction& g) const {
        switch (g.opcode) {
            case Op::OpConstantTrue: return {point(1.0)};
            case Op::OpConstantFalse: return {point(0.0)};
            case Op::OpConstantNull: return Range(components(g.type), point(0.0));
            case Op::OpConstant: {
                const auto t = globals_.find(g.type);
                if (t == globals_.end()) return {};
                if (t->second->opcode == Op::OpTypeFloat && t->second->operandWord(0) == 32) {
                    const std::uint32_t bits = g.operandWord(0);
                    float f = 0.0F;
                    std::memcpy(&f, &bits, sizeof f);
                    return {point(f)};
                }
                if (t->second->opcode == Op::OpTypeInt && t->second->operandWord(0) == 32)
                    return {
                        point(t->second->operandWord(1) == 1
                                  ? static_cast<double>(static_cast<std::int32_t>(g.operandWord(0)))
                                  : static_cast<double>(g.operandWord(0)))};
                return {};
            }
            case Op::OpConstantComposite: {
                Range r;
                for (const ir::Word& w : g.operands) {
                    const auto part = ranges_.find(w.value);
                    if (part == ranges_.end()) return {};
                    r.insert(r.end(), part->second.begin(), part->second.end());
                }
                return r;
            }
            default: return {};
        }
    }

    Range of(Id id, unsigned n) const {
        const auto r = ranges_.find(id);
        if (r != ranges_.end() && !r->second.empty()) return r->second;
        return Range(n, kAll);
    }

    // Component c of an operand, a scalar standing for every component.
    static Interval at(const Range& r, unsigned c) { return r.size() == 1 ? r[0] : r.at(c); }

    template <typename F>
    Range perComponent(unsigned n, F f) const {
        Range r;
        for (unsigned c = 0; c < n; ++c) r.push_back(f(c));
        return r;
    }

    Range rangeOf(const ir::Instruction& inst) const {
        const unsigned n = components(inst.type);
        auto operand = [&](std::size_t i) { return of(inst.operandWord(i), n); };
        if (!isFloat(inst.type) && !isInteger(inst.type) && inst.opcode != Op::OpSelect &&
            inst.opcode != Op::OpCompositeExtract && inst.opcode != Op::OpCompositeConstruct)
            return Range(n, kAll);
        switch (inst.opcode) {
            case Op::OpConvertSToF:
            case Op::OpConvertUToF: return operand(0);
            case Op::OpConvertFToS:
            case Op::OpConvertFToU: {  // truncation, monotone
                const Range a = operand(0);
                return perComponent(n, [&](unsigned c) {
                    const Interval i = at(a, c);
                    return i.empty() ? i : Interval{std::trunc(i.lo), std::trunc(i.hi)};
                });
            }
            case Op::OpSMod:
            case Op::OpUMod: {  // of integers: [0, y - 1] for y > 0, [y + 1, 0] for y < 0
                // GLSL leaves % of a negative operand to the implementation (lavapipe gives
                // -1 % 3 = -1), so a dividend that may be negative gives |r| < |y| either sign.
                const Range a = operand(0);
                const Range b = operand(1);
                return perComponent(n, [&](unsigned c) {
                    const Interval d = at(b, c);
                    const bool signedDividend = inst.opcode == Op::OpSMod && !(at(a, c).lo >= 0.0);
                    const double most = std::max(std::abs(d.lo), std::abs(d.hi)) - 1.0;
                    if (signedDividend && (d.lo > 0.0 || d.hi < 0.0)) return Interval{-most, most};
                    if (d.lo > 0.0) return Interval{0.0, d.hi - 1.0};
                    if (d.hi < 0.0) return Interval{d.lo + 1.0, 0.0};
                    return kAll;
                });
            }
            case Op::OpSNegate:
            case Op::OpFNegate: {
                const Range a = operand(0);
                return perComponent(n, [&](unsigned c) { return negate(at(a, c)); });
            }
            case Op::OpIAdd:
            case Op::OpISub:
            case Op::OpFAdd:
            case Op::OpFSub: {
                const Range a = operand(0);
                const Range b = operand(1);
                const bool sub = inst.opcode == Op::OpFSub || inst.opcode == Op::OpISub;
                return perComponent(n, [&](unsigned c) {
                    return add(at(a, c), sub ? negate(at(b, c)) : at(b, c));
                });
            }
            case Op::OpIMul:
            case Op::OpFMul:
            case Op::OpVectorTimesScalar: {
                const Range a = operand(0);
                const Range b = of(inst.operandWord(1), 1);
                const bool same = inst.operandWord(0) == inst.operandWord(1);
                if (n == 1 && inst.opcode != Op::OpVectorTimesScalar)
                    if (const std::optional<Interval> q =
                            sharedFactor(inst.operandWord(0), inst.operandWord(1)))
                        return {*q};
                return perComponent(n, [&](unsigned c) {
                    return same ? square(at(a, c)) : multiply(at(a, c), at(b, c));
                });
            }
            case Op::OpFDiv: {
                const Range a = operand(0);
                const Range b = operand(1);
                return perComponent(
                    n, [&](unsigned c) { return multiply(at(a, c), reciprocal(at(b, c))); });
            }
            case Op::OpDot: {
                const unsigned k = components(typeOf(inst.operandWord(0)));
                const Range a = of(inst.operandWord(0), k);
                const Range b = of(inst.operandWord(1), k);
                const bool same = inst.operandWord(0) == inst.operandWord(1);
                Interval sum = point(0.0);
                for (unsigned c = 0; c < k; ++c)
                    sum = add(sum, same ? square(at(a, c)) : multiply(at(a, c), at(b, c)));
                const double bound = product(norm(inst.operandWord(0)), norm(inst.operandWord(1))) *
                                     (1.0 + kRelative);
                return {intersect(sum, {-bound, bound})};
            }
            case Op::OpSelect: {
                const Range a = operand(1);
                const Range b = operand(2);
                return perComponent(n, [&](unsigned c) { return hull(at(a, c), at(b, c)); });
            }
            case Op::OpCompositeConstruct: {
                Range r;
                for (const ir::Word& w : inst.operands) {
                    const Range part = of(w.value, 1);
                    r.insert(r.end(), part.begin(), part.end());
                }
                return r.size() == n ? r : Range(n, kAll);
            }
            case Op::OpCompositeExtract: {
                const Range whole = of(inst.operandWord(0), 0);
                const std::size_t c = inst.operandWord(1);
                return inst.operands.size() == 2 && c < whole.size() ? Range{whole[c]}
                                                                     : Range(n, kAll);
            }
            case Op::OpVectorShuffle: {
                const Range a = of(inst.operandWord(0), 0);
                const Range b = of(inst.operandWord(1), 0);
                Range r;
                for (std::size_t i = 2; i < inst.operands.size(); ++i) {
                    const std::size_t c = inst.operandWord(i);
                    if (c < a.size())
                        r.push_back(a[c]);
                    else if (c - a.size() < b.size())
                        r.push_back(b[c - a.size()]);
                    else
                        r.push_back(kAll);
                }
                return r.size() == n ? r : Range(n, kAll);
            }
            case Op::OpFMod: {
                const Range b = operand(1);
                return perComponent(n, [&](unsigned c) {
                    const Interval d = at(b, c);
                    if (d.lo > 0.0) return Interval{0.0, d.hi};  // mod's result has y's sign
                    if (d.hi < 0.0) return Interval{d.lo, 0.0};
                    return kAll;
                });
            }
            case Op::OpExtInst: return glslRange(inst, n);
            default: return Range(n, kAll);
        }
    }

    // Bounds on the Euclidean length of float vectors, which intervals per component do not
    // keep: |normalize(x)| = 1, |s x| = |s| |x|, |a +- b| <= |a| + |b|, and the reflection
    // |2 (A.B) A - B| = |B| for a unit A (below). A dot product lies within the product of its
    // operands' lengths, a component within the length.
    static double lengthOf(const Range& r) {
        double sum = 0.0;
        for (const Interval& i : r) sum += std::max(i.lo * i.lo, i.hi * i.hi);
        return std::sqrt(sum);
    }
    double norm(Id value) const {
        if (const auto n = norms_.find(value); n != norms_.end()) return n->second;
        if (const auto r = ranges_.find(value); r != ranges_.end() && r->second.size() > 1)
            return lengthOf(r->second);
        return INFINITY;
    }
    const ir::Instruction* definition(Id value) const {
        const auto d = definitions_.find(value);
        return d == definitions_.end() ? nullptr : d->second;
    }
    // A product whose factors are functions of one value x: (-x) x = -x^2 <= 0, (c x) x = c x^2
    // and x (c - x) <= c^2 / 4 for a constant c (the affine forms that independent intervals
    // lose).
    std::optional<Interval> sharedFactor(Id a, Id b) const {
        for (std::size_t side = 0; side < 2; ++side) {
            const Id x = side == 0 ? a : b;
            const ir::Instruction* other = definition(side == 0 ? b : a);
            if (other == nullptr) continue;
            const Range xs = ranges_.count(x) != 0 ? ranges_.at(x) : Range{kAll};
            if (xs.size() != 1) continue;
            if (other->opcode == Op::OpFNegate && other->operandWord(0) == x)
                return negate(square(xs[0]));
            if (other->opcode == Op::OpFMul)  // (c x) x = c x^2: exp(-2.0 * x * x)
                for (std::size_t k = 0; k < 2; ++k)
                    if (other->operandWord(1 - k) == x)
                        if (const std::optional<double> c = constantOf(other->operandWord(k))) {
                            const Interval sq = square(xs[0]);
                            if (*c == 0.0) return Interval{0.0, 0.0};
                            return *c > 0.0 ? Interval{*c * sq.lo, *c * sq.hi}
                                            : Interval{*c * sq.hi, *c * sq.lo};
                        }
            if (other->opcode == Op::OpFSub && other->operandWord(1) == x)
                if (const std::optional<double> c = constantOf(other->operandWord(0)))
                    return parabola(xs[0], *c);
        }
        return std::nullopt;
    }
    std::optional<double> constantOf(Id value) const {
        const auto r = ranges_.find(value);
        if (globals_.count(value) == 0 || r == ranges_.end() || r->second.size() != 1 ||
            r->second[0].lo != r->second[0].hi)
            return std::nullopt;
        return r->second[0].lo;
    }
    bool isConstant(Id value, double x) const {
        const auto r = ranges_.find(value);
        return globals_.count(value) != 0 && r != ranges_.end() && r->second.size() == 1 &&
               r->second[0].lo == x && r->second[0].hi == x;
    }
    bool isGlsl(const ir::Instruction* inst, std::uint32_t f) const {
        return inst != nullptr && inst->opcode == Op::OpExtInst && inst->operandWord(1) == f;
    }
    // Whether d is A.B (or B.A).
    bool isDotOf(Id d, Id a, Id b) const {
        const ir::Instruction* dot = definition(d);
        if (dot == nullptr || dot->opcode != Op::OpDot) return false;
        const Id x = dot->operandWord(0);
        const Id y = dot->operandWord(1);
        return (x == a && y == b) || (x == b && y == a);
    }
    // c A - B with c = 2 g and g = A.B or max(A.B, 0): |c A - B|^2 = 4 g (g |A|^2 - A.B) + |B|^2,
    // which is |B|^2 for |A| = 1, as g (g - A.B) = 0 in both cases. For |A| <= alpha and
    // |B| <= beta it is at most beta^2 + 4 g^2 (alpha^2 - 1) <= beta^2 + 4 alpha^2 beta^2
    // (alpha^2 - 1). The reflection of -B about A, as the scenes' lighting writes it.
    double reflectionLength(const ir::Instruction& inst) const {
        const ir::Instruction* scaled = definition(inst.operandWord(0));
        if (scaled == nullptr || scaled->opcode != Op::OpVectorTimesScalar) return INFINITY;
        const Id a = scaled->operandWord(0);
        const Id b = inst.operandWord(1);
        const ir::Instruction* twice = definition(scaled->operandWord(1));
        if (twice == nullptr || twice->opcode != Op::OpFMul) return INFINITY;
        Id g = twice->operandWord(1);
        if (!isConstant(twice->operandWord(0), 2.0)) {
            if (!isConstant(g, 2.0)) return INFINITY;
            g = twice->operandWord(0);
        }
        const ir::Instruction* gDef = definition(g);
        if (isGlsl(gDef, GLSLstd450FMax)) {
            const Id x = gDef->operandWord(2);
            const Id y = gDef->operandWord(3);
            if (isConstant(y, 0.0))
                g = x;
            else if (isConstant(x, 0.0))
                g = y;
            else
                return INFINITY;
        }
        if (!isDotOf(g, a, b)) return INFINITY;
        const double alpha = norm(a);
        const double beta = norm(b);
        return std::sqrt(beta * beta +
                         4.0 * alpha * alpha * beta * beta * std::max(alpha * alpha - 1.0, 0.0));
    }
    double lengthOf(const ir::Instruction& inst) const {
        switch (inst.opcode) {
            case Op::OpFNegate:
            case Op::OpCopyObject: return norm(inst.operandWord(0));
            case Op::OpVectorTimesScalar: {
                const Interval s = of(inst.operandWord(1), 1)[0];
                return product(norm(inst.operandWord(0)), std::max(std::abs(s.lo), std::abs(s.hi)));
            }
            case Op::OpFAdd: return norm(inst.operandWord(0)) + norm(inst.operandWord(1));
            case Op::OpFSub:
                return std::min(reflectionLength(inst),
                                norm(inst.operandWord(0)) + norm(inst.operandWord(1)));
            case Op::OpSelect:
                return std::max(norm(inst.operandWord(1)), norm(inst.operandWord(2)));
            case Op::OpExtInst:
                if (inst.operandWord(1) == GLSLstd450Normalize) return 1.0;
                return INFINITY;
            default: return INFINITY;
        }
    }

    Id typeOf(Id value) const {
        const auto t = types_.find(value);
        return t == types_.end() ? 0 : t->second;
    }

    Range glslRange(const ir::Instruction& inst, unsigned n) const {
        auto argument = [&](std::size_t i) { return of(inst.operandWord(2 + i), n); };
        auto each = [&](auto f) {
            const Range a = argument(0);
            return perComponent(n, [&](unsigned c) { return f(at(a, c)); });
        };
        switch (inst.operandWord(1)) {
            case GLSLstd450Pow: {  // of a base in [0, inf): monotone in it for a fixed exponent
                const Range a = argument(0);
                const Range q = argument(1);
                return perComponent(n, [&](unsigned c) {
                    const Interval x{std::max(at(a, c).lo, 0.0), std::max(at(a, c).hi, 0.0)};
                    const Interval y = at(q, c);
                    if (y.lo != y.hi || !std::isfinite(y.lo) || y.lo == 0.0)
                        return Interval{0.0, INFINITY};
                    const Interval ends{std::pow(x.lo, y.lo), std::pow(x.hi, y.lo)};
                    return y.lo > 0.0 ? ends : Interval{ends.hi, ends.lo};
                });
            }
            case GLSLstd450FMin:
            case GLSLstd450FMax: {
                const Range a = argument(0);
                const Range b = argument(1);
                const bool min = inst.operandWord(1) == GLSLstd450FMin;
                return perComponent(n, [&](unsigned c) {
                    const Interval x = at(a, c);
                    const Interval y = at(b, c);
                    return min ? Interval{std::min(x.lo, y.lo), std::min(x.hi, y.hi)}
                               : Interval{std::max(x.lo, y.lo), std::max(x.hi, y.hi)};
                });
            }
            case GLSLstd450FClamp: {
                const Range x = argument(0);
                const Range lo = argument(1);
                const Range hi = argument(2);
                return perComponent(n, [&](unsigned c) {
                    const Interval l = at(lo, c);
                    const Interval h = at(hi, c);
                    const Interval v = at(x, c);
                    return Interval{std::min(std::max(v.lo, l.lo), h.lo),
                                    std::min(std::max(v.hi, l.hi), h.hi)};
                });
            }
            case GLSLstd450FMix: {
                const Range a = argument(0);
                const Range b = argument(1);
                const Range t = argument(2);
                return perComponent(n, [&](unsigned c) {
                    const Interval w = at(t, c);
                    if (w.lo >= 0.0 && w.hi <= 1.0) return hull(at(a, c), at(b, c));
                    return add(at(a, c), multiply(add(at(b, c), negate(at(a, c))), w));
                });
            }
            case GLSLstd450Fma: {
                const Range a = argument(0);
                const Range b = argument(1);
                const Range d = argument(2);
                const bool same = inst.operandWord(2) == inst.operandWord(3);
                if (n == 1)
                    if (const std::optional<Interval> q =
                            sharedFactor(inst.operandWord(2), inst.operandWord(3)))
                        return {add(*q, at(d, 0))};
                return perComponent(n, [&](unsigned c) {
                    return add(same ? square(at(a, c)) : multiply(at(a, c), at(b, c)), at(d, c));
                });
            }
            case GLSLstd450Length: return {{0.0, norm(inst.operandWord(2)) * (1.0 + kRelative)}};
            default: break;
        }
        const FunctionFacts* f = facts_(inst.operandWord(1));
        if (f == nullptr || f->range == nullptr) return Range(n, kAll);
        return each(f->range);
    }

    std::unordered_map<Id, const ir::Instruction*> globals_;
    std::unordered_map<Id, Id> types_;  // of every value
    std::unordered_map<Id, Range> ranges_;
    std::unordered_map<Id, double> norms_;  // of float vectors, an upper bound
    std::unordered_map<Id, const ir::Instruction*> definitions_;
    FunctionFactsOf facts_;
};

}  // namespace

std::unordered_map<ir::Id, Range> valueRanges(const ir::Module& module,
                                              const ir::Function& function, FunctionFactsOf facts,
                                              const std::unordered_set<ir::Id>& unbounded) {
    return Analysis(module, facts).run(function, unbounded);
}

std::unordered_set<ir::Id> integerValues(const ir::Module& module, const ir::Function& function,
                                         FunctionFactsOf facts) {
    std::unordered_set<Id> integral;
    // Constants whose every component is an integer.
    const std::unordered_map<Id, Range> constants = Analysis(module, facts).run(ir::Function{});
    for (const auto& [id, range] : constants)
        if (!range.empty() && std::all_of(range.begin(), range.end(), [](const Interval& i) {
                return i.lo == i.hi && std::isfinite(i.lo) && std::floor(i.lo) == i.lo;
            }))
            integral.insert(id);
    // Scalars and vectors of integers.
    std::unordered_set<Id> integerTypes;
    for (const ir::Instruction& g : module.section(ir::Section::Global))
        if (g.opcode == Op::OpTypeInt ||
            (g.opcode == Op::OpTypeVector && integerTypes.count(g.operandWord(0)) != 0))
            integerTypes.insert(g.result);
    auto all = [&](const ir::Instruction& inst, std::size_t first) {
        for (std::size_t i = first; i < inst.operands.size(); ++i)
            if (inst.operands[i].isId && integral.count(inst.operands[i].value) == 0) return false;
        return true;
    };
    for (const ir::Block& block : function.blocks)
        for (const ir::Instruction& inst : block.body) {
            bool is = false;
            switch (inst.opcode) {
                case Op::OpConvertSToF:
                case Op::OpConvertUToF: is = true; break;
                case Op::OpFAdd:
                case Op::OpFSub:
                case Op::OpFNegate:
                case Op::OpFMul:
                case Op::OpVectorTimesScalar:
                case Op::OpCompositeConstruct:
                case Op::OpCompositeExtract:
                case Op::OpVectorShuffle:
                case Op::OpCopyObject: is = all(inst, 0); break;
                case Op::OpSelect: is = all(inst, 1); break;
                case Op::OpFMod: is = all(inst, 0); break;
                case Op::OpExtInst:
                    if (const FunctionFacts* f = facts(inst.operandWord(1)))
                        is = f->integral || (f->integralOfIntegers && all(inst, 2));
                    break;
                default: break;
            }
            if (integerTypes.count(inst.type) != 0) is = true;
            if (is && inst.result != 0) integral.insert(inst.result);
        }
    return integral;
}

Interval hull(const Range& range) {
    if (range.empty()) return kAll;
    Interval h = range[0];
    for (const Interval& i : range) h = hull(h, i);
    return h;
}

std::string describe(const Range& range) {
    const Interval h = hull(range);
    if (h.empty()) return "empty";
    auto end = [](double x) {
        if (std::isinf(x)) return std::string(x < 0 ? "-inf" : "inf");
        char text[32];
        std::snprintf(text, sizeof text, "%.6g", x);
        return std::string(text);
    };
    return std::string(std::isinf(h.lo) ? "(" : "[") + end(h.lo) + ", " + end(h.hi) +
           (std::isinf(h.hi) ? ")" : "]");
}

}  // namespace blc::analysis
