#include "rules/cell_enumeration.hpp"

#include <spirv/unified1/GLSL.std.450.h>

#include <array>

namespace blc::rules {

using ir::Id;
using spv::Op;

const CellEnumeration::Law& CellEnumeration::law(Emitter& e, const Values& values, Id cell) {
    if (const auto known = laws_.find(cell); known != laws_.end()) return known->second;
    const Moments m = values.moments(cell);
    const Id type = e.typeOf(m.mean);
    const unsigned n = e.components(type);
    const Id scalar = e.floatType();
    const Id one = e.constant(scalar, 1.0F);
    const Id zero = e.constant(scalar, 0.0F);
    const Id half = e.constant(scalar, 0.5F);
    // Per component: the integers k - 1, k, k + 1 and their probabilities. With d = m - k and
    // s = v + d², P(k + 1) - P(k - 1) = d and P(k + 1) + P(k - 1) = s match the mean and the
    // variance; a law on two integers (d, v = d(1 - d)) comes out exactly.
    std::vector<std::array<Id, 3>> integers(n);
    std::vector<std::array<Id, 3>> probabilities(n);
    Law law;
    for (unsigned c = 0; c < n; ++c) {
        const Id mean = n == 1 ? m.mean : e.extract(m.mean, c);
        const Id var =
            e.materialize(n == 1 ? m.var : (m.var == 0 ? 0 : e.extract(m.var, c)), scalar);
        const Id k = e.ext(GLSLstd450RoundEven, scalar, {mean});
        const Id d = e.sub(mean, k);
        const Id s = e.add(var, e.square(d));
        integers[c] = {e.sub(k, one), k, e.add(k, one)};
        const Id above = e.ext(GLSLstd450FMax, scalar, {zero, e.mul(half, e.add(s, d))});
        const Id below = e.ext(GLSLstd450FMax, scalar, {zero, e.mul(half, e.sub(s, d))});
        const Id middle = e.ext(GLSLstd450FMax, scalar, {zero, e.sub(one, s)});
        probabilities[c] = {below, middle, above};
        const Id fits = e.op(Op::OpFOrdLessThanEqual, e.asBool(scalar), {s, one});
        law.onThreeIntegers =
            c == 0 ? fits : e.op(Op::OpLogicalAnd, e.asBool(scalar), {law.onThreeIntegers, fits});
    }
    const std::size_t points = n == 1 ? 3 : 9;
    for (std::size_t j = 0; j < points; ++j) {
        std::vector<Id> parts;
        Id weight = 0;
        for (unsigned c = 0, rest = static_cast<unsigned>(j); c < n; ++c, rest /= 3) {
            parts.push_back(integers[c][rest % 3]);
            weight = weight == 0 ? probabilities[c][rest % 3]
                                 : e.mul(weight, probabilities[c][rest % 3]);
        }
        law.points.push_back(e.construct(type, parts));
        law.weights.push_back(weight);
    }
    return laws_.emplace(cell, std::move(law)).first->second;
}

// A copy of `value`'s original instruction at the law's point `point`, its operands of the same
// cell copied likewise.
Id CellEnumeration::at(Emitter& e, const Values& values, Id value, Id cell, std::size_t point) {
    if (value == cell) return law(e, values, cell).points[point];
    if (const auto copied = copies_.find({value, point}); copied != copies_.end())
        return copied->second;
    ir::Instruction copy = *values.definition(value);
    for (ir::Word& w : copy.operands) {
        if (!w.isId) continue;
        const auto c = cellOf_.find(w.value);
        w.value = c != cellOf_.end() && c->second == cell ? at(e, values, w.value, cell, point)
                                                          : values.moments(w.value).mean;
    }
    copy.result = e.builder().freshId();
    decorateLike(e, copy.result, value);
    e.keep(copy);
    copies_[{value, point}] = copy.result;
    return copy.result;
}

void CellEnumeration::decorateLike(Emitter& e, Id copy, Id original) {
    std::vector<ir::Instruction>& annotations = e.module().section(ir::Section::Annotation);
    if (!decorationsRead_) {
        for (const ir::Instruction& a : annotations)
            if (a.opcode == Op::OpDecorate) decorations_.emplace(a.operandWord(0), a);
        decorationsRead_ = true;
    }
    const auto [first, last] = decorations_.equal_range(original);
    for (auto d = first; d != last; ++d) {
        ir::Instruction decoration = d->second;
        decoration.operands[0].value = copy;
        annotations.push_back(std::move(decoration));
    }
}

Moments CellEnumeration::moments(Emitter& e, const Values& values, Id value, Id cell,
                                 const Moments& gaussian, bool alone) {
    const Law& l = law(e, values, cell);
    const Id type = values.definition(value)->type;
    // Integers and bools are carried as floats (a value without a rule still has its own type).
    const Id floats = e.floatVector(e.components(type));
    const bool vector = e.components(floats) > 1;
    auto asFloats = [&](Id x) {
        if (e.isBoolType(type))
            return e.op(Op::OpSelect, floats,
                        {x, e.constant(floats, 1.0F), e.constant(floats, 0.0F)});
        if (e.isIntType(type))
            return e.op(e.isSignedIntType(type) ? Op::OpConvertSToF : Op::OpConvertUToF, floats,
                        {x});
        return x;
    };
    auto perComponent = [&](Id condition) {
        return vector
                   ? e.construct(e.asBool(floats), std::vector<Id>(e.components(floats), condition))
                   : condition;
    };
    // Moments about the value at k (the middle point), so that a large value with a small
    // spread keeps its variance; a point of probability 0 adds nothing, even an infinite value.
    const std::size_t middle = l.points.size() / 2;
    const Id centre = asFloats(at(e, values, value, cell, middle));
    const Id zero = e.constant(floats, 0.0F);
    Id shift = zero;
    Id second = zero;
    // Past three integers (s > 1) the probabilities sum to s: renormalised, for the law alone.
    Id total = 0;
    if (alone)
        for (const Id w : l.weights) total = e.add(total, w);
    for (std::size_t j = 0; j < l.points.size(); ++j) {
        if (j == middle) continue;
        const Id w = alone ? e.op(Op::OpFDiv, e.floatType(), {l.weights[j], total}) : l.weights[j];
        const Id possible = perComponent(e.op(Op::OpFOrdGreaterThan, e.asBool(e.floatType()),
                                              {w, e.constant(e.floatType(), 0.0F)}));
        auto weighted = [&](Id y) {
            const Id product = vector ? e.op(Op::OpVectorTimesScalar, floats, {y, w}) : e.mul(y, w);
            return e.op(Op::OpSelect, floats, {possible, product, zero});
        };
        const Id x = e.sub(asFloats(at(e, values, value, cell, j)), centre);
        shift = e.add(shift, weighted(x));
        second = e.add(second, weighted(e.square(x)));
    }
    const Id mean = e.add(centre, shift);
    const Id var = e.ext(GLSLstd450FMax, floats, {zero, e.sub(second, e.square(shift))});
    if (alone) return {mean, var, {}};
    const Id condition = perComponent(l.onThreeIntegers);
    return {e.op(Op::OpSelect, floats, {condition, mean, gaussian.mean}),
            e.op(Op::OpSelect, floats, {condition, var, e.materialize(gaussian.var, floats)}),
            {}};
}

}  // namespace blc::rules
