#include "rules/rule_helpers.hpp"

#include "rules/linear_part.hpp"

#include <cmath>

namespace blc::rules {

using spv::Op;

Id sumComponents(Emitter& e, Id value) {
    if (value == 0) return 0;
    const Id type = e.typeOf(value);
    if (e.components(type) == 1) return value;
    return e.op(Op::OpDot, e.floatType(), {value, e.constant(type, 1.0F)});
}

Id dotOf(Emitter& e, Id a, Id b) {
    if (a == 0 || b == 0) return 0;
    return e.components(e.typeOf(a)) == 1 ? e.mul(a, b) : e.op(Op::OpDot, e.floatType(), {a, b});
}

Id timesScalar(Emitter& e, Id value, Id scalar) {
    if (value == 0 || scalar == 0) return 0;
    const Id type = e.typeOf(value);
    return e.components(type) == 1 ? e.mul(value, scalar)
                                   : e.op(Op::OpVectorTimesScalar, type, {value, scalar});
}

Id isFinite(Emitter& e, Id value) {
    const Id type = e.asBool(e.typeOf(value));
    return e.op(Op::OpLogicalNot, type,
                {e.op(Op::OpLogicalOr, type,
                      {e.op(Op::OpIsNan, type, {value}), e.op(Op::OpIsInf, type, {value})})});
}

Moments fromSampleSums(Emitter& e, Id type, Id base, Id empty, Id sum, Id squares, Id total) {
    const Id zero = e.constant(type, 0.0F);
    const Id boolType = e.asBool(type);
    const Id mass = e.ext(GLSLstd450FMax, type, {total, e.constant(type, 1e-30F)});
    const Id shift = e.op(Op::OpFDiv, type, {sum, mass});
    const Id spread = e.sub(e.op(Op::OpFDiv, type, {squares, mass}), e.square(shift));
    const Id largest = e.constant(type, 3.4e38F);
    const Id held = e.op(Op::OpSelect, type,
                         {e.op(Op::OpIsInf, boolType, {squares}), largest,
                          e.ext(GLSLstd450NClamp, type, {spread, zero, largest})});
    const Id mean =
        e.ext(GLSLstd450NClamp, type, {e.add(base, shift), e.constant(type, -3.4e38F), largest});
    const Id none = e.op(Op::OpFOrdEqual, boolType, {total, zero});
    return {e.op(Op::OpSelect, type, {none, empty, mean}), held};
}

Moments exactAtZero(Emitter& e, Id original, const Moments& rule, const std::vector<Id>& vars) {
    Id total = 0;
    for (const Id v : vars) total = e.add(total, sumComponents(e, v));
    if (total == 0) return rule;  // no operand varies: nothing to select
    const Id type = e.typeOf(original);
    const unsigned n = e.components(type);
    Id zero =
        e.op(Op::OpFOrdEqual, e.builder().typeBool(), {total, e.constant(e.floatType(), 0.0F)});
    if (n > 1) zero = e.construct(e.asBool(type), std::vector<Id>(n, zero));
    return {e.op(Op::OpSelect, type, {zero, original, e.materialize(rule.mean, type)}),
            e.op(Op::OpSelect, type, {zero, e.constant(type, 0.0F), e.materialize(rule.var, type)}),
            rule.linear};  // exactly 0 where no operand varies
}

namespace {

// recomputedFrom's walk: the value's new id and whether it depends on a seed, by value.
std::pair<Id, bool> recomputed(Emitter& e, const Values& values, Id value,
                               const std::map<Id, Id>& seeds, unsigned depth,
                               std::map<Id, std::pair<Id, bool>>& done) {
    if (const auto s = seeds.find(value); s != seeds.end()) return {s->second, true};
    if (const auto d = done.find(value); d != done.end()) return d->second;
    const Moments m = values.moments(value);
    const ir::Instruction* def = values.definition(value);
    std::pair<Id, bool> result{m.mean, false};
    if (m.varying() && def != nullptr && depth < 16) {
        ir::Instruction copy = *def;
        bool seeded = false;
        for (std::size_t i = def->opcode == Op::OpExtInst ? 2 : 0; i < copy.operands.size(); ++i) {
            if (!copy.operands[i].isId) continue;
            const auto [id, fromSeed] =
                recomputed(e, values, copy.operands[i].value, seeds, depth + 1, done);
            copy.operands[i].value = id;
            seeded = seeded || fromSeed;
        }
        if (seeded) {
            result = {e.op(copy.opcode, copy.type, copy.operands), true};
            e.decorations().copy(value, result.first);
        }
    }
    done[value] = result;
    return result;
}

}  // namespace

Id recomputedFrom(Emitter& e, const Values& values, Id value, const std::map<Id, Id>& seeds) {
    std::map<Id, std::pair<Id, bool>> done;
    return recomputed(e, values, value, seeds, 0, done).first;
}

namespace {

// `range`'s ends as floats no tighter than they are, per component of `type`.
Id rangeEnd(Emitter& e, Id type, const analysis::Range& range, bool upper) {
    std::vector<float> ends;
    for (const analysis::Interval& i : range) {
        const double end = upper ? i.hi : i.lo;
        float f = static_cast<float>(end);
        if (upper ? f < end : f > end) f = std::nextafter(f, upper ? INFINITY : -INFINITY);
        ends.push_back(f);
    }
    if (ends.size() == 1) return e.constant(type, ends[0]);
    std::vector<Id> parts;
    for (const float f : ends) parts.push_back(e.builder().constantFloat(f));
    return e.builder().constantComposite(type, parts);
}

}  // namespace

Moments withinRange(Emitter& e, const Moments& x, const analysis::Range& range) {
    const Id type = e.typeOf(x.mean);
    const Id lo = rangeEnd(e, type, range, false);
    const Id hi = rangeEnd(e, type, range, true);
    // Where the variance is 0 the mean is the original value, whatever it is (a NaN, or a value
    // of an implementation-defined % beyond the range); elsewhere held within the range, a NaN
    // at its lower end.
    const Id spreads = e.op(spv::Op::OpFOrdGreaterThan, e.asBool(type),
                            {e.materialize(x.var, type), e.constant(type, 0.0F)});
    const Id mean = e.op(spv::Op::OpSelect, type,
                         {spreads, e.ext(GLSLstd450NClamp, type, {x.mean, lo, hi}), x.mean});
    const Id spread = e.mul(e.sub(mean, lo), e.sub(hi, mean));
    // NMax and NMin: a NaN bound (an infinite mean) gives no variance, a NaN variance the bound.
    const Id bound = e.ext(GLSLstd450NMax, type, {spread, e.constant(type, 0.0F)});
    const Id var = e.ext(GLSLstd450NMin, type, {x.var, bound});
    if (x.linear.empty()) return {mean, var};
    // var / old <= 1; where the old variance is 0 so is the new one, and the ratio.
    const Id ratio = e.op(spv::Op::OpFDiv, type,
                          {var, e.ext(GLSLstd450NMax, type, {x.var, e.constant(type, 1e-30F)})});
    return {mean, var, scaled(e, x.linear, e.ext(GLSLstd450Sqrt, type, {ratio}))};
}

Id productVariance(Emitter& e, const Moments& a, const Moments& b, bool same) {
    // m (m v) rather than m^2 v: 0 for v = 0 where m^2 overflows (inf * 0 would be NaN); the
    // sum held to the largest float, where the true variance is beyond it.
    auto times = [&](Id m, Id v) { return v == 0 ? Id{0} : e.mul(m, e.mul(m, v)); };
    Id var = 0;
    if (same) {  // Var(X^2) = 4 m^2 v + 2 v^2
        var = e.add(e.scale(times(a.mean, a.var), 4.0F), e.scale(e.square(a.var), 2.0F));
    } else {
        var = e.add(e.add(times(a.mean, b.var), times(b.mean, a.var)), e.mul(a.var, b.var));
    }
    if (var == 0) return 0;
    return e.ext(GLSLstd450NMin, e.typeOf(var), {var, e.constant(e.typeOf(var), 3.4e38F)});
}

Id probability(Emitter& e, const Moments& b, Id boolType) {
    if (b.varying()) return b.mean;
    const Id type = e.asFloat(boolType);
    return e.op(Op::OpSelect, type, {b.mean, e.constant(type, 1.0F), e.constant(type, 0.0F)});
}

Moments bernoulli(Emitter& e, Id p) {
    const Id type = e.typeOf(p);
    return {p, e.mul(p, e.sub(e.constant(type, 1.0F), p))};
}

Id meanDeviationVariance(Emitter& e, Id resultType, const std::vector<Moments>& operands) {
    if (resultType == 0 || e.isBoolType(resultType) || e.asFloat(resultType) != resultType)
        return 0;
    Id sum = 0;
    unsigned count = 0;
    for (const Moments& m : operands)
        if (m.varying() && e.typeOf(m.var) == resultType) {
            sum = e.add(sum, e.ext(GLSLstd450Sqrt, resultType, {m.var}));
            ++count;
        }
    if (count == 0) return 0;
    return e.square(e.scale(sum, 1.0F / static_cast<float>(count)));
}

std::optional<Moments> moduloByFract(Emitter& e, const ir::Instruction& inst,
                                     const std::vector<Moments>& operands, RuleContext& context,
                                     const char* fractFunction) {
    if (operands[1].varying()) {
        context.why = "mod() with a varying divisor";
        return std::nullopt;
    }
    e.keep(inst);
    const Id y = operands[1].mean;
    const Id t = e.op(Op::OpFDiv, inst.type, {operands[0].mean, y});
    const Id tv = e.op(Op::OpFDiv, inst.type, {operands[0].var, e.square(y)});
    // y fract(x / y) has the slope of fract in t = x / y, on x's own coefficients.
    const Moments f =
        momentsWithSlope(e, fractFunction, inst.type, {t, tv}, Moments{t, tv, operands[0].linear});
    const Moments rule{e.mul(y, f.mean), e.mul(e.square(y), f.var), f.linear};
    return exactAtZero(e, inst.result, rule, {operands[0].var});
}

std::optional<Moments> clampBy(Emitter& e, const ir::Instruction& inst,
                               const std::vector<Moments>& operands, RuleContext& context,
                               const char* function) {
    if (operands[1].varying() || operands[2].varying()) {
        context.why = "clamp() with varying bounds (write min(max(x, lo), hi))";
        return std::nullopt;
    }
    const std::vector<Id> args = {operands[0].mean, operands[0].var, operands[1].mean,
                                  operands[2].mean};
    return momentsWithSlope(e, function, inst.type, args, operands[0]);
}

std::optional<Moments> smoothstepBy(Emitter& e, const ir::Instruction& inst,
                                    const std::vector<Moments>& operands, RuleContext& context,
                                    const char* function) {
    if (operands[0].varying() || operands[1].varying()) {
        context.why = "smoothstep() with varying edges";
        return std::nullopt;
    }
    const std::vector<Id> args = {operands[0].mean, operands[1].mean, operands[2].mean,
                                  operands[2].var};
    return momentsWithSlope(e, function, inst.type, args, operands[2]);
}

std::optional<Moments> linearMap(Emitter& e, const ir::Instruction& inst,
                                 const std::vector<Moments>& operands, RuleContext& context,
                                 const std::function<Id(Id)>& column,
                                 const std::function<Id(const Moments&)>& vectorPart) {
    const bool matrixFirst = inst.opcode == Op::OpMatrixTimesVector;
    const Moments& matrix = operands[matrixFirst ? 0 : 1];
    const Moments& vector = operands[matrixFirst ? 1 : 0];
    if (matrix.varying()) {
        context.why = "a product with a varying matrix";
        return std::nullopt;
    }
    e.keep(inst);
    const Id matrixType = e.typeOf(matrix.mean);
    const ir::Instruction* type = e.builder().findGlobal(matrixType);
    std::vector<Id> columns;
    for (unsigned k = 0; k < type->operandWord(1); ++k)
        columns.push_back(column(e.op(Op::OpCompositeExtract, type->operandWord(0),
                                      std::vector<ir::Word>{ir::id(matrix.mean), ir::literal(k)})));
    const Id mapped = e.construct(matrixType, columns);
    auto map = [&](Id m, Id x) {
        return matrixFirst ? e.op(inst.opcode, inst.type, {m, x})
                           : e.op(inst.opcode, inst.type, {x, m});
    };
    if (vector.linear.empty()) return Moments{inst.result, map(mapped, vectorPart(vector))};
    // The linear part goes through M exactly; only the residual through `column`.
    const Linear linear = eachCoefficient(vector.linear, [&](Id g) { return map(matrix.mean, g); });
    const Id rest = map(mapped, vectorPart(Moments{vector.mean, residual(e, vector)}));
    return Moments{inst.result, e.add(rest, squaredNorm(e, linear)), linear};
}

std::optional<Moments> onRange(Emitter& e, const ir::Instruction& inst,
                               const std::vector<Moments>& operands, const RuleContext& context,
                               const char* clamped, const char* whole) {
    const analysis::Interval range =
        context.ranges.empty() ? analysis::Interval{} : context.ranges[0];
    const Moments& x = operands[0];
    const bool unbounded = range.empty() || (!std::isfinite(range.lo) && !std::isfinite(range.hi));
    const Id f = e.floatType();
    const std::vector<Id> args =
        unbounded ? std::vector<Id>{x.mean, x.var}
                  : std::vector<Id>{x.mean, x.var, e.constant(f, static_cast<float>(range.lo)),
                                    e.constant(f, static_cast<float>(range.hi))};
    const char* function = unbounded ? whole : clamped;
    return momentsWithSlope(e, function, inst.type, args, x);
}

std::optional<Moments> powerBy(Emitter& e, const ir::Instruction& inst,
                               const std::vector<Moments>& operands, RuleContext& context,
                               const char* bounded) {
    if (operands[1].varying()) {
        context.why = "pow() with a varying exponent (write exp(y * log(x)) if x > 0)";
        return std::nullopt;
    }
    const Moments& x = operands[0];
    const analysis::Interval range =
        context.ranges.empty() ? analysis::Interval{} : context.ranges[0];
    const bool whole = bounded == nullptr || range.empty() || !std::isfinite(range.hi);
    const Id f = e.floatType();
    const std::vector<Id> args =
        whole ? std::vector<Id>{x.mean, x.var, operands[1].mean}
              : std::vector<Id>{x.mean, x.var, operands[1].mean,
                                e.constant(f, static_cast<float>(std::max(range.lo, 0.0))),
                                e.constant(f, static_cast<float>(range.hi))};
    const char* function = whole ? "blc_power_moments" : bounded;
    return momentsWithSlope(e, function, inst.type, args, x);
}

bool comparesLess(Op op) {
    return op == Op::OpFOrdLessThan || op == Op::OpFUnordLessThan ||
           op == Op::OpFOrdLessThanEqual || op == Op::OpFUnordLessThanEqual;
}

bool comparesStrictly(Op op) {
    return op == Op::OpFOrdLessThan || op == Op::OpFUnordLessThan || op == Op::OpFOrdGreaterThan ||
           op == Op::OpFUnordGreaterThan;
}

Moments orderingProbability(Emitter& e, const ir::Instruction& inst,
                            const std::vector<Moments>& operands, Id spread, Id variance) {
    const bool less = comparesLess(inst.opcode);
    const bool strict = comparesStrictly(inst.opcode);
    const Id a = operands[0].mean;
    const Id b = operands[1].mean;
    const Id d = less ? e.sub(b, a) : e.sub(a, b);
    const Id type = e.asFloat(inst.type);
    Moments r =
        e.callPerComponent("blc_comparison_moments", type, {d, spread, e.constantBool(strict)});
    const Linear& la = operands[0].linear;
    const Linear& lb = operands[1].linear;
    if (variance != 0)
        r.linear =
            throughSlope(e, "blc_comparison_moments", {d, spread},
                         Moments{d, variance, less ? minus(e, lb, la) : minus(e, la, lb)}, r, type);
    return r;
}

Id nonNegative(Emitter& e, Id v) {
    return v == 0 ? 0 : e.ext(GLSLstd450FMax, e.typeOf(v), {v, e.constant(e.typeOf(v), 0.0F)});
}

Id heldToFloats(Emitter& e, Id var) {
    if (var == 0) return 0;
    const Id type = e.typeOf(var);
    const Id largest = e.constant(type, 3.4e38F);
    // A rule that held its variance already (a product's) needs no second bound.
    if (const ir::Instruction* last = e.recent(var);
        last != nullptr && last->opcode == spv::Op::OpExtInst &&
        (last->operandWord(1) == GLSLstd450NMin || last->operandWord(1) == GLSLstd450FMin) &&
        last->operandWord(3) == largest)
        return var;
    return e.ext(GLSLstd450NMin, type, {var, largest});
}

Id differenceVariance(Emitter& e, const Moments& a, const Moments& b) {
    const Id twice = e.scale(covariance(e, a, b), 2.0F);
    const Id var = e.add(a.var, b.var);
    return twice == 0 ? var : nonNegative(e, e.sub(var, twice));
}

Moments difference(Emitter& e, const Moments& a, const Moments& b) {
    return {e.sub(a.mean, b.mean), differenceVariance(e, a, b), minus(e, a.linear, b.linear)};
}

bool isBlcSet(const ir::Instruction& inst, const RuleContext& context) {
    return context.values != nullptr && context.values->setFor(inst).kind == RuleSet::Kind::Blc;
}

}  // namespace blc::rules
