// The records of the GLSL.std.450 instructions. A new function gets a row here: its blc rule
// (with the runtime functions it calls, runtime_names.hpp) or the reason it has none, what the
// analyses know of it, and its derivatives if it is smooth.
#include "rules/glsl_functions.hpp"

#include "rules/blc_handlers.hpp"
#include "rules/rule_helpers.hpp"
#include "rules/runtime_names.hpp"

#include <spirv/unified1/GLSL.std.450.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace blc::rules {
namespace {

using spv::Op;

Id divide(Emitter& e, Id type, Id a, Id b) { return e.op(Op::OpFDiv, type, {a, b}); }
Id one(Emitter& e, Id type) { return e.constant(type, 1.0F); }
constexpr float kLn2 = static_cast<float>(std::numbers::ln2);

// sin' = cos, sin'' = -sin.
constexpr Derivatives kSinDerivatives{
    [](Emitter& e, Id type, Id u, Id, Id) { return e.ext(GLSLstd450Cos, type, {u}); },
    [](Emitter& e, Id, Id, Id y, Id, Id) { return e.sub(0, y); }};
constexpr Derivatives kCosDerivatives{
    [](Emitter& e, Id type, Id u, Id, Id) { return e.sub(0, e.ext(GLSLstd450Sin, type, {u})); },
    [](Emitter& e, Id, Id, Id y, Id, Id) { return e.sub(0, y); }};
constexpr Derivatives kExpDerivatives{[](Emitter&, Id, Id, Id y, Id) { return y; },
                                      [](Emitter&, Id, Id, Id y, Id, Id) { return y; }};
constexpr Derivatives kExp2Derivatives{
    [](Emitter& e, Id, Id, Id y, Id) { return e.scale(y, kLn2); },
    [](Emitter& e, Id, Id, Id y, Id, Id) { return e.scale(y, kLn2 * kLn2); }};
constexpr Derivatives kLogDerivatives{
    [](Emitter& e, Id type, Id u, Id, Id) { return divide(e, type, one(e, type), u); },
    [](Emitter& e, Id, Id, Id, Id, Id first) { return e.sub(0, e.square(first)); }};
constexpr Derivatives kLog2Derivatives{
    [](Emitter& e, Id type, Id u, Id, Id) {
        return divide(e, type, e.constant(type, static_cast<float>(1.0 / std::numbers::ln2)), u);
    },
    [](Emitter& e, Id, Id, Id, Id, Id first) { return e.scale(e.square(first), -kLn2); }};
constexpr Derivatives kSqrtDerivatives{
    [](Emitter& e, Id type, Id, Id y, Id) { return divide(e, type, e.constant(type, 0.5F), y); },
    [](Emitter& e, Id type, Id u, Id, Id, Id first) {
        return divide(e, type, first, e.scale(u, -2.0F));
    }};
constexpr Derivatives kInverseSqrtDerivatives{
    [](Emitter& e, Id type, Id u, Id y, Id) { return divide(e, type, e.scale(y, -0.5F), u); },
    [](Emitter& e, Id type, Id u, Id, Id, Id first) {
        return divide(e, type, e.scale(first, -1.5F), u);
    }};
constexpr Derivatives kAtanDerivatives{
    // 1 / (1 + u^2), -2 u / (1 + u^2)^2
    [](Emitter& e, Id type, Id u, Id, Id) {
        return divide(e, type, one(e, type), e.add(one(e, type), e.square(u)));
    },
    [](Emitter& e, Id, Id u, Id, Id, Id first) {
        return e.mul(e.scale(u, -2.0F), e.square(first));
    }};
constexpr Derivatives kPowDerivatives{
    // q u^(q-1), q (q-1) u^(q-2)
    [](Emitter& e, Id type, Id u, Id, Id q) {
        return e.mul(q, e.ext(GLSLstd450Pow, type, {u, e.sub(q, one(e, type))}));
    },
    [](Emitter& e, Id type, Id u, Id, Id q, Id) {
        const Id q1 = e.sub(q, one(e, type));
        return e.mul(e.mul(q, q1), e.ext(GLSLstd450Pow, type, {u, e.sub(q1, one(e, type))}));
    }};

using analysis::FunctionFacts;
using analysis::Interval;

GlslFunction rule(Rule blc, FunctionFacts facts = {}, Derivatives derivatives = {}) {
    return {blc, nullptr, derivatives, facts};
}
GlslFunction none(const char* why, FunctionFacts facts = {}) {
    return {std::nullopt, why, {}, facts};
}

constexpr char kTrig[] = "trigonometric and hyperbolic functions besides sin, cos, atan";
constexpr char kParts[] = "splitting a float into parts";
constexpr char kMatrix[] = "products of matrices";
constexpr char kPacking[] = "packing, integer and interpolation functions";

constexpr Interval kNonNegative{0.0, INFINITY};
constexpr double kTwoPi = 2.0 * std::numbers::pi;

Interval plusMinusOne(Interval) { return {-1.0, 1.0}; }
// round and roundEven: a half rounds either way (GLSL leaves round's direction to the device);
// + 0.0 makes an end of -0 a 0.
Interval halfWay(Interval a) { return {std::ceil(a.lo - 0.5) + 0.0, std::floor(a.hi + 0.5)}; }
Interval zeroToOne(Interval) { return {0.0, 1.0}; }
// log and log2: increasing on (0, inf), unbounded below at 0 (and undefined below it).
template <typename F>
Interval logarithm(Interval a, F log) {
    return a.lo > 0.0 ? increasing(a, log) : Interval{-INFINITY, a.hi > 0.0 ? log(a.hi) : INFINITY};
}
Interval naturalLogarithm(Interval a) {
    return logarithm(a, [](double x) { return std::log(x); });
}
Interval binaryLogarithm(Interval a) {
    return logarithm(a, [](double x) { return std::log2(x); });
}

// Smooth in every argument, its range from the analysis's own reasoning.
constexpr FunctionFacts kSmooth{.smooth = true};
// An integer where its arguments are integers (min, max, clamp).
constexpr FunctionFacts kIntegralOfIntegers{.integralOfIntegers = true};
// Reads its vector arguments across components (faceforward, refract).
constexpr FunctionFacts kAcrossComponents{.componentwise = false};

}  // namespace

const std::map<std::uint32_t, GlslFunction>& glslFunctions() {
    using namespace blc_rule;
    static const std::map<std::uint32_t, GlslFunction> records = {
        {GLSLstd450Fma, rule({"product and sum", true, 6, fma, true}, kSmooth)},
        {GLSLstd450Sin,
         rule({"Gaussian closed form, or the truncated Gaussian on a bounded range", false, 150,
               clampedDomain<kGaussianSin, kSin>},
              {.range = plusMinusOne, .period = kTwoPi, .smooth = true}, kSinDerivatives)},
        {GLSLstd450Cos,
         rule({"Gaussian closed form", true, 12, unary<kCos>},
              {.range = plusMinusOne, .period = kTwoPi, .smooth = true}, kCosDerivatives)},
        {GLSLstd450Exp,
         rule({"log-normal, exp(k x^2) exactly, or the truncated Gaussian on a bounded range",
               false, 150, exponential},
              {.range =
                   [](Interval a) { return increasing(a, [](double x) { return std::exp(x); }); },
               .smooth = true},
              kExpDerivatives)},
        {GLSLstd450FAbs, rule({"folded normal, or over the periods of an affine function of fract",
                               true, 25, absolute},
                              {.range = analysis::absolute, .integralOfIntegers = true})},
        {GLSLstd450FSign,
         rule({"normal probability", true, 20, unary<kSign>}, {.range = plusMinusOne})},
        {GLSLstd450Fract,
         rule({"erf sum or Fourier series, or the renormalised box on a bounded range", false, 150,
               fract},
              {.range =
                   [](Interval a) {
                       // Within one unit interval fract is x - k; else all of [0, 1] (1 by
                       // rounding).
                       const double k = std::floor(a.lo);
                       if (std::isfinite(k) && a.hi < k + 1.0) return Interval{a.lo - k, a.hi - k};
                       return Interval{0.0, 1.0};
                   },
               .period = 1.0})},
        {GLSLstd450Floor,
         rule({"erf sum or Fourier series", true, 120, unary<kFloor>},
              {.range =
                   [](Interval a) { return increasing(a, [](double x) { return std::floor(x); }); },
               .integral = true,
               .stepsAt = 0.0F})},
        {GLSLstd450Ceil,
         rule({"floor of the negation", true, 120, unary<kCeil>},
              {.range =
                   [](Interval a) { return increasing(a, [](double x) { return std::ceil(x); }); },
               .integral = true,
               .stepsAt = 0.0F})},
        {GLSLstd450Round, rule({"floor of x + 1/2", true, 120, unary<kRound>},
                               {.range = halfWay, .integral = true, .stepsAt = 0.5F})},
        {GLSLstd450RoundEven, rule({"floor of x + 1/2", true, 120, unary<kRoundEven>},
                                   {.range = halfWay, .integral = true, .stepsAt = 0.5F})},
        {GLSLstd450Exp2,
         rule({"log-normal", true, 8, unary<kExp2>},
              {.range =
                   [](Interval a) { return increasing(a, [](double x) { return std::exp2(x); }); },
               .smooth = true},
              kExp2Derivatives)},
        {GLSLstd450Log2, rule({"box kernel", false, 20, unary<kLog2>},
                              {.range = binaryLogarithm, .domain = kNonNegative, .smooth = true},
                              kLog2Derivatives)},
        {GLSLstd450Degrees, rule({"constant factor", true, 2, constantFactor}, {.affine = true})},
        {GLSLstd450Radians, rule({"constant factor", true, 2, constantFactor}, {.affine = true})},
        {GLSLstd450Atan,
         rule({"second-order Taylor", false, 12, unary<kAtan>},
              {.range =
                   [](Interval a) { return increasing(a, [](double x) { return std::atan(x); }); }},
              kAtanDerivatives)},
        {GLSLstd450Sqrt,
         rule({"box kernel, or over the normal above a max's cut", false, 20, squareRoot},
              {.range =
                   [](Interval a) {
                       return Interval{std::sqrt(std::max(a.lo, 0.0)),
                                       std::sqrt(std::max(a.hi, 0.0))};
                   },
               .domain = kNonNegative,
               .smooth = true},
              kSqrtDerivatives)},
        {GLSLstd450InverseSqrt,
         rule({"box kernel", false, 20, unary<kInverseSqrt>},
              {.range =
                   [](Interval a) {
                       return a.lo > 0.0
                                  ? Interval{1.0 / std::sqrt(a.hi), 1.0 / std::sqrt(a.lo)}
                                  : Interval{a.hi > 0.0 ? 1.0 / std::sqrt(a.hi) : 0.0, INFINITY};
                   },
               .domain = kNonNegative,
               .smooth = true},
              kInverseSqrtDerivatives)},
        {GLSLstd450Log, rule({"box kernel", false, 20, unary<kLog>},
                             {.range = naturalLogarithm, .domain = kNonNegative, .smooth = true},
                             kLogDerivatives)},
        {GLSLstd450Pow,
         rule({"box kernel, or the truncated Gaussian on a base bounded above, or over the normal "
               "above a max's cut",
               false, 150, blc_rule::power},
              {.domain = kNonNegative, .smooth = true}, kPowDerivatives)},
        {GLSLstd450Step, rule({"normal probability", true, 20, step}, {.range = zeroToOne})},
        {GLSLstd450FMax, rule({"Clark's maximum", true, 30, maximum}, kIntegralOfIntegers)},
        {GLSLstd450FMin, rule({"Clark's maximum", true, 30, maximum}, kIntegralOfIntegers)},
        {GLSLstd450NMax, rule({"Clark's maximum", true, 30, maximum}, kIntegralOfIntegers)},
        {GLSLstd450NMin, rule({"Clark's maximum", true, 30, maximum}, kIntegralOfIntegers)},
        {GLSLstd450NClamp, rule({"clamped moments", true, 60, clamp<kClamp>}, kIntegralOfIntegers)},
        {GLSLstd450FClamp, rule({"clamped moments", true, 60, clamp<kClamp>}, kIntegralOfIntegers)},
        {GLSLstd450SmoothStep,
         rule({"clamped polynomial moments", true, 80, smoothstep<kSmoothStep>},
              {.range = zeroToOne})},
        {GLSLstd450FMix, rule({"linear, independent weight", false, 8, mix, true}, kSmooth)},
        {GLSLstd450Length, rule({"box kernel on the squared length", false, 30, length}, kSmooth)},
        {GLSLstd450Distance,
         rule({"box kernel on the squared difference", false, 32, distance}, kSmooth)},
        {GLSLstd450Cross, rule({"products and their difference", false, 30, cross},
                               {.smooth = true, .componentwise = false})},
        {GLSLstd450Reflect, rule({"dot product, product and difference", false, 30, reflect},
                                 {.smooth = true, .componentwise = false})},
        {GLSLstd450FaceForward,
         rule({"probability and product", false, 40, faceForward}, kAcrossComponents)},
        {GLSLstd450Refract, rule({"dot product, square root of a max, products and a probability",
                                  false, 90, refraction},
                                 kAcrossComponents)},
        {GLSLstd450Normalize,
         rule({"box kernel on the squared length", false, 40, normalize},
              {.range = plusMinusOne, .smooth = true, .componentwise = false})},
        {GLSLstd450Atan2,
         rule({"second-order Taylor, wrapped as atan2 wraps but where read periodically", false, 24,
               atan2},
              {.range =
                   [](Interval) {
                       return Interval{-std::numbers::pi, std::numbers::pi};
                   }})},

        {GLSLstd450Trunc,
         none("truncation (write floor() or ceil() for a known sign)", {.integral = true})},
        {GLSLstd450Tan, none(kTrig, kSmooth)},
        {GLSLstd450Asin, none(kTrig, {.domain = Interval{-1.0, 1.0}})},
        {GLSLstd450Acos, none(kTrig, {.domain = Interval{-1.0, 1.0}})},
        {GLSLstd450Sinh, none(kTrig)},
        {GLSLstd450Cosh, none(kTrig)},
        {GLSLstd450Tanh, none(kTrig)},
        {GLSLstd450Asinh, none(kTrig)},
        {GLSLstd450Acosh, none(kTrig)},
        {GLSLstd450Atanh, none(kTrig)},
        {GLSLstd450Modf, none(kParts)},
        {GLSLstd450ModfStruct, none(kParts)},
        {GLSLstd450Frexp, none(kParts)},
        {GLSLstd450FrexpStruct, none(kParts)},
        {GLSLstd450Ldexp, none(kParts)},
        {GLSLstd450Determinant, none(kMatrix)},
        {GLSLstd450MatrixInverse, none(kMatrix)},
        {GLSLstd450IMix, none(kPacking)},
        {GLSLstd450SAbs, none(kPacking)},
        {GLSLstd450SSign, none(kPacking)},
        {GLSLstd450UMin, none(kPacking)},
        {GLSLstd450SMin, none(kPacking)},
        {GLSLstd450UMax, none(kPacking)},
        {GLSLstd450SMax, none(kPacking)},
        {GLSLstd450UClamp, none(kPacking)},
        {GLSLstd450SClamp, none(kPacking)},
        {GLSLstd450PackSnorm4x8, none(kPacking)},
        {GLSLstd450PackUnorm4x8, none(kPacking)},
        {GLSLstd450PackSnorm2x16, none(kPacking)},
        {GLSLstd450PackUnorm2x16, none(kPacking)},
        {GLSLstd450PackHalf2x16, none(kPacking)},
        {GLSLstd450PackDouble2x32, none(kPacking)},
        {GLSLstd450UnpackSnorm2x16, none(kPacking)},
        {GLSLstd450UnpackUnorm2x16, none(kPacking)},
        {GLSLstd450UnpackHalf2x16, none(kPacking)},
        {GLSLstd450UnpackSnorm4x8, none(kPacking)},
        {GLSLstd450UnpackUnorm4x8, none(kPacking)},
        {GLSLstd450UnpackDouble2x32, none(kPacking)},
        {GLSLstd450FindILsb, none(kPacking)},
        {GLSLstd450FindSMsb, none(kPacking)},
        {GLSLstd450FindUMsb, none(kPacking)},
        {GLSLstd450InterpolateAtCentroid, none(kPacking)},
        {GLSLstd450InterpolateAtSample, none(kPacking)},
        {GLSLstd450InterpolateAtOffset, none(kPacking)},
    };
    return records;
}

const GlslFunction* glslFunction(const ir::Instruction& inst) {
    const auto r = glslFunctions().find(inst.operandWord(1));
    return r == glslFunctions().end() ? nullptr : &r->second;
}

const analysis::FunctionFacts* glslFacts(std::uint32_t function) {
    const auto r = glslFunctions().find(function);
    return r == glslFunctions().end() ? nullptr : &r->second.facts;
}

}  // namespace blc::rules
