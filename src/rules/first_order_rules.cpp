// The "blc:linear" set (docs/rules.md, "First order"): the blc table with its smooth functions
// taken to first order at the mean, f(X) ~ f(m) + f'(m) (X - m). The mean is the original value,
// the linear part f'(m) g, the variance f'(m)^2 v (for several operands, the gradient's). Cheap,
// and close where f is nearly linear across the input's spread (a camera's normalize, a
// parallax's sqrt and sin of slowly varying values); wrong where it is not, which blc tune
// measures. Non-smooth functions (step, fract, max, clamp, ...) and products keep blc's rules.
#include "rules/rule_helpers.hpp"
#include "rules/rule_sets.hpp"

#include <spirv/unified1/GLSL.std.450.h>

#include <cmath>
#include <numbers>

namespace blc::rules {
namespace {

using spv::Op;
using Operands = std::vector<Moments>;
using Result = std::optional<Moments>;

// A slope held finite (a pole's infinite derivative, a NaN one, become +-1e18) so that a
// variance of 0 stays 0 and a finite input gives no NaN.
Id finite(Emitter& e, Id slope, Id type) {
    return e.ext(GLSLstd450NClamp, type,
                 {slope, e.constant(type, -1e18F), e.constant(type, 1e18F)});
}

// 1/x, held finite as a slope is (1/0 is a pole's slope).
Id finiteInverse(Emitter& e, Id x, Id type) {
    return finite(e, e.op(Op::OpFDiv, type, {e.constant(type, 1.0F), x}), type);
}

// f(X) ~ f(m) + slope (X - m): `value` is f(m), already computed.
Moments firstOrder(Emitter& e, Id value, Id slope, const Moments& x, Id type) {
    const Id s = finite(e, slope, type);
    return {value, e.mul(e.square(s), x.var), scaled(e, x.linear, s)};
}

// f'(m) from m and f(m) for the functions of one argument.
Id derivative(Emitter& e, std::uint32_t function, Id m, Id value, Id type) {
    auto c = [&](double v) { return e.constant(type, static_cast<float>(v)); };
    auto div = [&](Id a, Id b) { return e.op(Op::OpFDiv, type, {a, b}); };
    switch (function) {
        case GLSLstd450Sin: return e.ext(GLSLstd450Cos, type, {m});
        case GLSLstd450Cos: return e.scale(e.ext(GLSLstd450Sin, type, {m}), -1.0F);
        case GLSLstd450Exp: return value;
        case GLSLstd450Exp2: return e.scale(value, static_cast<float>(std::numbers::ln2));
        case GLSLstd450Log: return div(c(1.0), m);
        case GLSLstd450Log2: return div(c(1.0 / std::numbers::ln2), m);
        case GLSLstd450Sqrt: return div(c(0.5), value);
        case GLSLstd450InverseSqrt: return div(e.scale(value, -0.5F), m);
        case GLSLstd450Atan: return div(c(1.0), e.add(c(1.0), e.square(m)));
        default: return 0;
    }
}

template <std::uint32_t kFunction>
Result smooth(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext&) {
    e.keep(inst);
    const Id m = ops[0].mean;
    return firstOrder(e, inst.result, derivative(e, kFunction, m, inst.result, inst.type), ops[0],
                      inst.type);
}

// pow(x, q) for a deterministic q: slope q x^(q - 1); a varying q keeps blc's rule (none).
Result power(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext& context) {
    if (ops[1].varying()) return blcRules().glsl.at(GLSLstd450Pow).emit(e, inst, ops, context);
    e.keep(inst);
    const Id q = ops[1].mean;
    const Id below = e.sub(q, e.constant(inst.type, 1.0F));
    const Id slope = e.mul(q, e.ext(GLSLstd450Pow, inst.type, {ops[0].mean, below}));
    return firstOrder(e, inst.result, slope, ops[0], inst.type);
}

// a / b for a varying b: the gradient (1/b, -a/b^2), so the linear part (g_a - r g_b) / b for
// r = a/b and the residuals' variance (r_a + r^2 r_b) / b^2. A deterministic b keeps blc's
// exact rule.
Result divide(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext& context) {
    if (!ops[1].varying()) return blcRules().core.at(Op::OpFDiv).emit(e, inst, ops, context);
    e.keep(inst);
    const Id type = inst.type;
    const Id inverse = finiteInverse(e, ops[1].mean, type);
    const Id ratio = inst.result;
    const Linear linear =
        combine(e, inverse, ops[0].linear, e.scale(e.mul(ratio, inverse), -1.0F), ops[1].linear);
    const Id rest = e.mul(e.add(residual(e, ops[0]), e.mul(e.square(ratio), residual(e, ops[1]))),
                          e.square(inverse));
    return Moments{inst.result, e.add(squaredNorm(e, linear), rest), linear};
}

// |x| for a vector x: the gradient n = x / |x|, so the linear part n . g_i and the residuals'
// variance (n*n) . r. A scalar's |x| keeps blc's folded normal.
Result length(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext& context) {
    const Id vector = e.typeOf(ops[0].mean);
    if (e.components(vector) == 1)
        return blcRules().glsl.at(GLSLstd450Length).emit(e, inst, ops, context);
    e.keep(inst);
    const Id f = e.floatType();
    const Id n = timesScalar(e, ops[0].mean, finiteInverse(e, inst.result, f));
    const Linear linear = eachCoefficient(ops[0].linear, [&](Id g) { return dotOf(e, n, g); });
    const Id rest = dotOf(e, e.mul(n, n), residual(e, ops[0]));
    return Moments{inst.result, e.add(squaredNorm(e, linear), rest), linear};
}

// x / |x| for a vector x: the Jacobian (I - n n^T) / |x| with n the result, so the linear part
// (g_i - n (n . g_i)) / |x| and, per component, the residuals' variance
// (r - 2 n^2 r + n^2 (n^2 . r)) / |x|^2. A scalar's sign keeps blc's rule.
Result normalize(Emitter& e, const ir::Instruction& inst, const Operands& ops,
                 RuleContext& context) {
    if (e.components(inst.type) == 1)
        return blcRules().glsl.at(GLSLstd450Normalize).emit(e, inst, ops, context);
    e.keep(inst);
    const Id f = e.floatType();
    const Id n = inst.result;
    const Id inverse = finiteInverse(e, e.ext(GLSLstd450Length, f, {ops[0].mean}), f);
    const Linear linear = eachCoefficient(ops[0].linear, [&](Id g) {
        return timesScalar(e, e.sub(g, timesScalar(e, n, dotOf(e, n, g))), inverse);
    });
    const Id r = residual(e, ops[0]);
    Id rest = 0;
    if (r != 0) {
        const Id squares = e.mul(n, n);
        const Id across = timesScalar(e, squares, dotOf(e, squares, r));
        rest = timesScalar(e, e.add(e.sub(r, e.scale(e.mul(squares, r), 2.0F)), across),
                           e.square(inverse));
    }
    return Moments{inst.result, e.add(squaredNorm(e, linear), rest), linear};
}

}  // namespace

const RuleTables& firstOrderRules() {
    static const RuleTables tables = [] {
        RuleTables t = blcRules();
        const char* name = "first order at the mean";
        t.core[Op::OpFDiv] = {"first order at the mean (a varying divisor)", false, 10, divide};
        for (const auto& [function, handler] :
             std::initializer_list<std::pair<std::uint32_t, Handler>>{
                 {GLSLstd450Sin, smooth<GLSLstd450Sin>},
                 {GLSLstd450Cos, smooth<GLSLstd450Cos>},
                 {GLSLstd450Exp, smooth<GLSLstd450Exp>},
                 {GLSLstd450Exp2, smooth<GLSLstd450Exp2>},
                 {GLSLstd450Log, smooth<GLSLstd450Log>},
                 {GLSLstd450Log2, smooth<GLSLstd450Log2>},
                 {GLSLstd450Sqrt, smooth<GLSLstd450Sqrt>},
                 {GLSLstd450InverseSqrt, smooth<GLSLstd450InverseSqrt>},
                 {GLSLstd450Atan, smooth<GLSLstd450Atan>},
                 {GLSLstd450Pow, power}})
            t.glsl[function] = {name, false, 6, handler};
        t.glsl[GLSLstd450Length] = {name, false, 12, length};
        t.glsl[GLSLstd450Normalize] = {name, false, 20, normalize};
        return t;
    }();
    return tables;
}

}  // namespace blc::rules
