// The range analysis is sound: every corpus shader and scene, run on lavapipe with every float
// value of its normalized entry stored, never gives a value outside its interval. The kernel is
// instrumented here: each float instruction's components go to the results buffer in place of
// the shader's result.
#include "analysis/ranges.hpp"
#include "frontend/normalize/step.hpp"
#include "glslang_module.hpp"
#include "ir/binary.hpp"
#include "ir/builder.hpp"
#include "ir/text.hpp"
#include "lavapipe.hpp"
#include "rules/glsl_functions.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <string>

namespace {

using namespace blc;
using ir::Id;
using spv::Op;

struct Probe {
    Id value;
    unsigned component;
    analysis::Interval interval;
};

// The kernel with every float component of main stored, per point, in the results buffer.
CompileResult instrument(const CompileResult& kernel, std::vector<Probe>* probes) {
    ir::ReadResult read = ir::readModule(kernel.spirv);
    REQUIRE(read.module);
    ir::Module& module = *read.module;
    ir::Function* main = frontend::entryFunction(module);
    REQUIRE(main != nullptr);
    REQUIRE(main->blocks.size() == 1);
    const std::unordered_map<Id, analysis::Range> ranges =
        analysis::valueRanges(module, *main, rules::glslFacts);
    ir::Builder b(module);
    const Id floatType = b.typeFloat(32);
    const Id uintType = b.typeInt(32, false);
    auto isFloat = [&](Id type) {
        if (type == floatType) return 1U;
        const ir::Instruction* t = b.findGlobal(type);
        return t != nullptr && t->opcode == Op::OpTypeVector && t->operandWord(0) == floatType
                   ? t->operandWord(1)
                   : 0U;
    };
    std::vector<ir::Instruction>& body = main->blocks[0].body;
    // The results buffer and the invocation index, from the shader's own result stores.
    Id results = 0;
    Id pointerType = 0;
    Id invocation = 0;
    for (const ir::Instruction& inst : body) {
        if (inst.opcode == Op::OpLoad && invocation == 0 && inst.type == uintType)
            invocation = inst.result;  // gl_GlobalInvocationID.x, the first uint main loads
        if (inst.opcode == Op::OpAccessChain && inst.type != 0) {
            const ir::Instruction* v = b.findGlobal(inst.operandWord(0));
            if (v != nullptr && v->opcode == Op::OpVariable && results == 0 &&
                std::any_of(body.begin(), body.end(), [&](const ir::Instruction& s) {
                    return s.opcode == Op::OpStore && s.operandWord(0) == inst.result;
                })) {
                results = inst.operandWord(0);
                pointerType = inst.type;
            }
        }
    }
    REQUIRE(results != 0);
    REQUIRE(invocation != 0);
    std::vector<ir::Instruction> instrumented;
    struct Stored {
        Id value;
        unsigned component;
        bool inVector;  // extracted from a vector first
    };
    std::vector<Stored> stored;
    for (ir::Instruction& inst : body) {
        if (inst.opcode == Op::OpStore) continue;  // the shader's result: probed below instead
        if (inst.opcode == Op::OpReturn) break;
        instrumented.push_back(inst);
        const unsigned n = inst.result != 0 ? isFloat(inst.type) : 0;
        for (unsigned c = 0; c < n; ++c) stored.push_back({inst.result, c, n > 1});
    }
    const unsigned count = static_cast<unsigned>(stored.size());
    instrumented.push_back(
        b.make(Op::OpIMul, uintType, {ir::id(invocation), ir::id(b.constantUInt(count))}));
    const Id base = instrumented.back().result;
    for (unsigned j = 0; j < count; ++j) {
        const auto [value, c, inVector] = stored[j];
        Id component = value;
        if (inVector) {
            instrumented.push_back(
                b.make(Op::OpCompositeExtract, floatType, {ir::id(value), ir::literal(c)}));
            component = instrumented.back().result;
        }
        instrumented.push_back(
            b.make(Op::OpIAdd, uintType, {ir::id(base), ir::id(b.constantUInt(j))}));
        const Id index = instrumented.back().result;
        instrumented.push_back(b.make(Op::OpAccessChain, pointerType,
                                      {ir::id(results), ir::id(b.constantInt(0)), ir::id(index)}));
        const Id pointer = instrumented.back().result;
        instrumented.push_back(b.make(Op::OpStore, 0, {ir::id(pointer), ir::id(component)}));
        const auto r = ranges.find(value);
        REQUIRE(r != ranges.end());
        probes->push_back({value, c, r->second.size() == 1 ? r->second[0] : r->second.at(c)});
    }
    instrumented.push_back(b.make(Op::OpReturn, 0, {}));
    body = std::move(instrumented);
    CompileResult out = kernel;
    out.spirv = ir::writeModule(module);
    const std::string invalid = ir::validate(out.spirv);
    INFO(invalid);
    REQUIRE(invalid.empty());
    out.entry.resultComponents = count;
    return out;
}

// How many values of `kernel`'s entry, at the `points` points of `inputs`, lie outside their
// intervals, the first five named; a NaN counts as outside only where `nanIsOutside`.
std::size_t valuesOutside(const CompileResult& kernel, const std::vector<float>& inputs,
                          std::size_t points, bool nanIsOutside) {
    std::vector<Probe> probes;
    const CompileResult probed = instrument(kernel, &probes);
    const std::vector<float> values = test::evaluateOrFail(probed, inputs);
    std::size_t outside = 0;
    for (std::size_t point = 0; point < points; ++point)
        for (std::size_t j = 0; j < probes.size(); ++j) {
            const float v = values[point * probes.size() + j];
            if ((std::isnan(v) && !nanIsOutside) || probes[j].interval.contains(v)) continue;
            if (outside++ < 5)
                UNSCOPED_INFO("point " << point << ": %" << probes[j].value << "["
                                       << probes[j].component << "] = " << v << " outside ["
                                       << probes[j].interval.lo << ", " << probes[j].interval.hi
                                       << "]");
        }
    return outside;
}

}  // namespace

TEST_CASE("every value lies in its interval", "[lavapipe]") {
    for (const std::string& file : test::corpusFiles()) {
        INFO(file);
        const CompileResult kernel = test::compileOrFail(file, CompileOptions{});
        std::vector<float> inputs;
        const std::size_t points = 256;
        for (unsigned i = 0; i < points; ++i) {
            for (unsigned p = 0; p < kernel.entry.parameterComponents.size(); ++p)
                for (unsigned c = 0; c < kernel.entry.parameterComponents[p]; ++c)
                    inputs.push_back(static_cast<float>(
                        std::fmod((i + 0.5) * (0.6180339887 + 0.1 * (c + p)), 1.0) * 480.0 -
                        (i % 7 == 0 ? 240.0 : 0.0)));
            for (unsigned c = 0; c < smoothedComponents(kernel.entry); ++c) inputs.push_back(0.0F);
        }
        CHECK(valuesOutside(kernel, inputs, points, false) == 0);
    }
}

TEST_CASE("the roundings lie in their intervals at the halves", "[lavapipe]") {
    // No corpus program rounds, and a half is where round's direction is the device's own.
    for (const char* expression :
         {"floor(clamp(x, 0.5, 2.5))", "ceil(clamp(x, 0.5, 2.5))", "round(clamp(x, 0.5, 2.5))",
          "roundEven(clamp(x, -2.5, 1.5))", "round(x * 0.5)", "roundEven(x - 0.5)"}) {
        INFO(expression);
        const CompileResult kernel = test::compileSourceOrFail(
            std::string("float shade(float x) { return ") + expression + "; }", CompileOptions{});
        std::vector<float> inputs;  // x, then its variance (0)
        for (int i = -16; i <= 16; ++i) {
            inputs.push_back(0.25F * static_cast<float>(i));
            inputs.push_back(0.0F);
        }
        CHECK(valuesOutside(kernel, inputs, inputs.size() / 2, true) == 0);
    }
}

TEST_CASE("products of a value with a function of it get its exact range", "[analysis]") {
    // Intervals taken as independent give (-x) x and x (c - x) the whole line; their exact ranges
    // are (-inf, 0] and (-inf, c^2 / 4] (widened by the analysis's relative 1e-6), and exp of the
    // first then lies in [0, 1]: what the clamped-domain rules need for exp(-x * x).
    CompileOptions options;
    options.kernel = Kernel::Bandlimited;
    const CompileResult result = test::compileSourceOrFail(
        "float shade(float x) { float a = exp(-x * x); float b = x * (3.0 - x); return a * b; }",
        options);
    std::map<std::string, std::string> ranges;
    for (const RuleChoice& c : result.rules) ranges[c.instruction] += c.range + " ";
    CHECK(ranges["Exp"] == "[0, 1] ");
    // The two products, in the order of the source: -x^2, then x (3 - x) <= 2.25, then a b.
    CHECK(ranges["OpFMul"].starts_with("(-inf, 0] (-inf, 2.25] "));
}

TEST_CASE("the range analysis gives the exact range where it is known", "[analysis]") {
    // An analysis that answered (-inf, inf) everywhere would pass the soundness test above. For
    // each expression of an unbounded x, the exact range of its outermost instruction (sin and cos
    // reach +-1, fract takes [0, 1), a square is >= 0, ...), with the analysis's widening of a
    // computed end by a relative 1e-6 for float rounding (docs/architecture.md, Analysis): 0.5 -
    // 0.5 is -5e-7, pi / 2 is 1.5708 as printed.
    struct Case {
        const char* expression;
        const char* instruction;  // the outermost instruction's name in the rule choices
        const char* range;
    };
    const std::vector<Case> cases = {
        {"sin(x)", "Sin", "[-1, 1]"},
        {"cos(3.0 * x)", "Cos", "[-1, 1]"},
        {"fract(x)", "Fract", "[0, 1]"},
        {"abs(x)", "FAbs", "[0, inf)"},
        {"exp(x)", "Exp", "[0, inf)"},
        {"clamp(x, -2.0, 3.0)", "FClamp", "[-2, 3]"},
        {"max(x, 2.0)", "FMax", "[2, inf)"},
        {"min(x, 2.0)", "FMin", "(-inf, 2]"},
        {"step(0.5, x)", "Step", "[0, 1]"},
        {"smoothstep(0.0, 1.0, x)", "SmoothStep", "[0, 1]"},
        {"sign(x)", "FSign", "[-1, 1]"},
        {"x * x", "OpFMul", "[0, inf)"},
        {"0.5 + 0.5 * sin(x)", "Fma", "[-5e-07, 1]"},
        {"2.0 * fract(x) - 1.0", "Fma", "[-1, 1]"},
        {"exp(-x * x)", "Exp", "[0, 1]"},
        {"exp(-2.0 * x * x)", "Exp", "[0, 1]"},  // (c x) x = c x^2
        {"(3.0 * x) * x", "OpFMul", "[0, inf)"},
        {"min(sin(x), 0.5)", "FMin", "[-1, 0.5]"},
        {"atan(x)", "Atan", "[-1.5708, 1.5708]"},
        {"log(clamp(x, 1.0, 2.0))", "Log", "[-1e-06, 0.693149]"},  // of [1 - 1e-6, 2 + 2e-6]
        {"log2(clamp(x, 4.0, 8.0))", "Log2", "[2, 3]"},
        {"sqrt(clamp(x, 4.0, 9.0))", "Sqrt", "[2, 3]"},
        {"floor(clamp(x, 0.5, 2.5))", "Floor", "[0, 2]"},
        {"ceil(clamp(x, 0.5, 2.5))", "Ceil", "[0.999999, 3]"},  // 1 widened as any end
        {"round(clamp(x, 0.5, 2.4))", "Round", "[0, 2]"},
        {"roundEven(clamp(x, 0.7, 2.5))", "RoundEven", "[0.999999, 3]"},
    };
    CompileOptions options;
    options.kernel = Kernel::Bandlimited;
    for (const Case& c : cases) {
        INFO(c.expression);
        const CompileResult result = test::compileSourceOrFail(
            std::string("float shade(float x) { return ") + c.expression + "; }", options);
        std::string last;
        for (const RuleChoice& choice : result.rules)
            if (choice.instruction == c.instruction) last = choice.range;
        CHECK(last == c.range);
    }
}
