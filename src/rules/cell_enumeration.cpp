#include "rules/cell_enumeration.hpp"

#include <spirv/unified1/GLSL.std.450.h>

#include <algorithm>
#include <array>

namespace blc::rules {

using ir::Id;
using spv::Op;

namespace {

// The mean and variance of component c of a value of n components, floats (a variance of 0
// materialized).
std::pair<Id, Id> componentMoments(Emitter& e, const Moments& m, unsigned c, unsigned n) {
    const Id mean = n == 1 ? m.mean : e.extract(m.mean, c);
    const Id var = n == 1 ? m.var : (m.var == 0 ? 0 : e.extract(m.var, c));
    return {mean, e.materialize(var, e.floatType())};
}

}  // namespace

const CellEnumeration::Law& CellEnumeration::law(Emitter& e, const Values& values, Id cell,
                                                 std::uint32_t read) {
    if (const auto known = laws_.find({cell, read}); known != laws_.end()) return known->second;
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
    std::vector<unsigned> enumerated;  // the components read
    Law law;
    for (unsigned c = 0; c < n; ++c) {
        const auto [mean, var] = componentMoments(e, m, c, n);
        const Id k = e.ext(GLSLstd450RoundEven, scalar, {mean});
        integers[c] = {k, k, k};
        if ((read >> c & 1U) == 0) continue;
        enumerated.push_back(c);
        const Id d = e.sub(mean, k);
        const Id s = e.add(var, e.square(d));
        integers[c] = {e.sub(k, one), k, e.add(k, one)};
        const Id above = e.ext(GLSLstd450FMax, scalar, {zero, e.mul(half, e.add(s, d))});
        const Id below = e.ext(GLSLstd450FMax, scalar, {zero, e.mul(half, e.sub(s, d))});
        const Id middle = e.ext(GLSLstd450FMax, scalar, {zero, e.sub(one, s)});
        probabilities[c] = {below, middle, above};
        const Id fits = e.op(Op::OpFOrdLessThanEqual, e.asBool(scalar), {s, one});
        law.onThreeIntegers = law.onThreeIntegers == 0 ? fits
                                                       : e.op(Op::OpLogicalAnd, e.asBool(scalar),
                                                              {law.onThreeIntegers, fits});
    }
    std::size_t points = 1;
    for (std::size_t c = 0; c < enumerated.size(); ++c) points *= 3;
    for (std::size_t j = 0; j < points; ++j) {
        std::vector<Id> parts;
        for (unsigned c = 0; c < n; ++c) parts.push_back(integers[c][1]);
        Id weight = 0;
        std::size_t rest = j;
        for (const unsigned c : enumerated) {
            parts[c] = integers[c][rest % 3];
            weight = weight == 0 ? probabilities[c][rest % 3]
                                 : e.mul(weight, probabilities[c][rest % 3]);
            rest /= 3;
        }
        law.points.push_back(e.construct(type, parts));
        law.weights.push_back(weight == 0 ? one : weight);
    }
    if (law.onThreeIntegers == 0) law.onThreeIntegers = e.constantBool(true);
    return laws_.emplace(std::make_pair(cell, read), std::move(law)).first->second;
}

Id CellEnumeration::copy(Emitter& e, const Values& values, Id value,
                         const std::function<Id(Id)>& operandAt) {
    ir::Instruction copy = *values.definition(value);
    for (ir::Word& w : copy.operands)
        if (w.isId) w.value = operandAt(w.value);
    copy.result = e.builder().freshId();
    if (!decorations_) decorations_.emplace(e.module());
    decorations_->copy(value, copy.result);
    e.keep(copy);
    return copy.result;
}

// A copy of `value`'s original instruction at the law's point `point`, its operands of the same
// cell copied likewise.
Id CellEnumeration::at(Emitter& e, const Values& values, Id value, Id cell, Id point) {
    if (value == cell) return point;
    if (const auto copied = copies_.find({value, point}); copied != copies_.end())
        return copied->second;
    const Id result = copy(e, values, value, [&](Id operand) {
        const auto c = cells_.cellOf.find(operand);
        const auto partly = cells_.partlyOf.find(operand);
        const bool ofCell =
            (c != cells_.cellOf.end() && c->second == cell) ||
            (partly != cells_.partlyOf.end() &&
             std::find(partly->second.begin(), partly->second.end(), cell) != partly->second.end());
        return ofCell ? at(e, values, operand, cell, point) : values.moments(operand).mean;
    });
    copies_[{value, point}] = result;
    return result;
}

const CellEnumeration::Pieces& CellEnumeration::pieces(Emitter& e, const Values& values,
                                                       Id source) {
    if (const auto known = pieces_.find(source); known != pieces_.end()) return known->second;
    const Moments m = values.moments(source);
    const Id type = e.typeOf(m.mean);
    const unsigned n = e.components(type);
    const Id scalar = e.floatType();
    const Id offset = e.constant(scalar, cells_.edgeOffset.at(source));
    const Id one = e.constant(scalar, 1.0F);
    // Per component: the pieces [b - 1, b), [b, b + 1) and [b + 1, b + 2) around the edge b
    // below the mean, two nodes each; their weights divided by the three pieces' mass.
    std::vector<std::array<Id, 6>> nodes(n);
    std::vector<std::array<Id, 6>> weights(n);
    Pieces p;
    for (unsigned c = 0; c < n; ++c) {
        const auto [mean, var] = componentMoments(e, m, c, n);
        const Id edge = e.add(e.ext(GLSLstd450Floor, scalar, {e.sub(mean, offset)}), offset);
        Id total = 0;
        for (unsigned piece = 0; piece < 3; ++piece) {
            const Id lo = e.add(edge, e.constant(scalar, static_cast<float>(piece) - 1.0F));
            const Id rule =
                e.call("blc_piece_nodes", e.floatVector(4), {mean, var, lo, e.add(lo, one)});
            const Id mass = e.extract(rule, 0);
            const Id w0 = e.extract(rule, 3);
            nodes[c][2 * piece] = e.extract(rule, 1);
            nodes[c][2 * piece + 1] = e.extract(rule, 2);
            weights[c][2 * piece] = e.mul(mass, w0);
            weights[c][2 * piece + 1] = e.mul(mass, e.sub(one, w0));
            total = e.add(total, mass);
        }
        // No mass in float (an infinite variance): every weight 0, the value at the mean.
        total = e.ext(GLSLstd450FMax, scalar, {total, e.constant(scalar, 1e-30F)});
        for (Id& w : weights[c]) w = e.op(Op::OpFDiv, scalar, {w, total});
        const Id narrow =
            e.op(Op::OpFOrdLessThanEqual, e.asBool(scalar), {var, e.constant(scalar, 0.25F)});
        p.narrow = c == 0 ? narrow : e.op(Op::OpLogicalAnd, e.asBool(scalar), {p.narrow, narrow});
    }
    const std::size_t count = n == 1 ? 6 : 36;
    for (std::size_t j = 0; j < count; ++j) {
        std::vector<Id> parts;
        Id weight = 0;
        std::size_t start = 0;
        for (unsigned c = 0, rest = static_cast<unsigned>(j), scale = 1; c < n;
             ++c, rest /= 6, scale *= 6) {
            parts.push_back(nodes[c][rest % 6]);
            weight = weight == 0 ? weights[c][rest % 6] : e.mul(weight, weights[c][rest % 6]);
            start += scale * (rest % 6 - rest % 2);
        }
        p.points.push_back(e.construct(type, parts));
        p.weights.push_back(weight);
        p.pieceStart.push_back(start);
    }
    p.middle = n == 1 ? 2 : 2 + 6 * 2;
    return pieces_.emplace(source, std::move(p)).first->second;
}

// A copy of `value`'s original instruction at node `node` of its source's pieces, its operands
// on the source copied likewise; a value of the cells alone once per piece.
Id CellEnumeration::atNode(Emitter& e, const Values& values, Id value, Id source,
                           std::size_t node) {
    const Pieces& p = pieces(e, values, source);
    if (value == source) return p.points[node];
    if (!cells_.pieceOf.at(value).onFraction) node = p.pieceStart[node];
    if (const auto copied = nodeCopies_.find({value, node}); copied != nodeCopies_.end())
        return copied->second;
    const Id result = copy(e, values, value, [&](Id operand) {
        const auto on = cells_.pieceOf.find(operand);
        const bool ofSource =
            operand == source || (on != cells_.pieceOf.end() && on->second.source == source);
        return ofSource ? atNode(e, values, operand, source, node) : values.moments(operand).mean;
    });
    nodeCopies_[{value, node}] = result;
    return result;
}

Moments CellEnumeration::weighted(Emitter& e, Id type, const std::vector<Id>& weights,
                                  std::size_t middle,
                                  const std::function<Id(std::size_t)>& valueAt) {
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
    const Id centre = asFloats(valueAt(middle));
    const Id zero = e.constant(floats, 0.0F);
    Id shift = zero;
    Id second = zero;
    for (std::size_t j = 0; j < weights.size(); ++j) {
        if (j == middle) continue;
        const Id w = weights[j];
        const Id possible = e.op(Op::OpFOrdGreaterThan, e.asBool(e.floatType()),
                                 {w, e.constant(e.floatType(), 0.0F)});
        const Id each =
            vector ? e.construct(e.asBool(floats), std::vector<Id>(e.components(floats), possible))
                   : possible;
        auto weighted = [&](Id y) {
            const Id product = vector ? e.op(Op::OpVectorTimesScalar, floats, {y, w}) : e.mul(y, w);
            return e.op(Op::OpSelect, floats, {each, product, zero});
        };
        const Id x = e.sub(asFloats(valueAt(j)), centre);
        shift = e.add(shift, weighted(x));
        second = e.add(second, weighted(e.square(x)));
    }
    return {e.add(centre, shift),
            e.ext(GLSLstd450FMax, floats, {zero, e.sub(second, e.square(shift))}),
            {}};
}

namespace {

// Where `narrow`, `exact`; elsewhere `gaussian`, per component.
Moments chosen(Emitter& e, Id narrow, const Moments& exact, const Moments& gaussian) {
    const Id floats = e.typeOf(exact.mean);
    const unsigned n = e.components(floats);
    const Id condition = n > 1 ? e.construct(e.asBool(floats), std::vector<Id>(n, narrow)) : narrow;
    return {e.op(Op::OpSelect, floats, {condition, exact.mean, gaussian.mean}),
            e.op(Op::OpSelect, floats, {condition, exact.var, e.materialize(gaussian.var, floats)}),
            {}};
}

}  // namespace

Moments CellEnumeration::moments(Emitter& e, const Values& values, Id value, Id cell,
                                 const Moments& gaussian, bool alone) {
    const Law& l = law(e, values, cell, cells_.cellComponents.at(value));
    // Past three integers (s > 1) the probabilities sum to s: renormalised, for the law alone.
    std::vector<Id> weights = l.weights;
    if (alone) {
        Id total = 0;
        for (const Id w : l.weights) total = e.add(total, w);
        for (Id& w : weights) w = e.op(Op::OpFDiv, e.floatType(), {w, total});
    }
    const Moments exact =
        weighted(e, values.definition(value)->type, weights, l.points.size() / 2,
                 [&](std::size_t j) { return at(e, values, value, cell, l.points[j]); });
    return alone ? exact : chosen(e, l.onThreeIntegers, exact, gaussian);
}

Moments CellEnumeration::pieceMoments(Emitter& e, const Values& values, Id value, Id source,
                                      const Moments& gaussian, bool alone) {
    const Pieces& p = pieces(e, values, source);
    const Moments exact =
        weighted(e, values.definition(value)->type, p.weights, p.middle,
                 [&](std::size_t j) { return atNode(e, values, value, source, j); });
    return alone ? exact : chosen(e, p.narrow, exact, gaussian);
}

}  // namespace blc::rules
