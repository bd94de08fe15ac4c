// The "blc:linear" set (docs/rules.md, "First order"): the blc table with its smooth functions
// taken to first order at the mean, f(X) ~ f(m) + f'(m) (X - m). The mean is the original value,
// the linear part f'(m) g, the variance f'(m)^2 v (for several operands, the gradient's). Cheap,
// and close where f is nearly linear across the input's spread (a camera's normalize, a
// parallax's sqrt and sin of slowly varying values); wrong where it is not, which blc tune
// measures. Non-smooth functions (step, fract, max, clamp, ...) and products keep blc's rules.
#include "rules/glsl_functions.hpp"
#include "rules/rule_helpers.hpp"
#include "rules/rule_sets.hpp"

#include <spirv/unified1/GLSL.std.450.h>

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

// f(X) for a function smooth in its first argument, by its record's derivative; pow(x, q) so
// for a deterministic q only (a varying q keeps blc's rule, none).
Result smooth(Emitter& e, const ir::Instruction& inst, const Operands& ops, RuleContext& context) {
    const bool exponent = ops.size() > 1;
    if (exponent && ops[1].varying()) return blcRules().find(inst)->emit(e, inst, ops, context);
    e.keep(inst);
    const Id slope = glslFunction(inst)->derivatives.first(e, inst.type, ops[0].mean, inst.result,
                                                           exponent ? ops[1].mean : 0);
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
        for (const auto& [function, record] : glslFunctions())
            if (record.derivatives) t.glsl[function] = {name, false, 6, smooth};
        t.glsl[GLSLstd450Length] = {name, false, 12, length};
        t.glsl[GLSLstd450Normalize] = {name, false, 20, normalize};
        return t;
    }();
    return tables;
}

}  // namespace blc::rules
