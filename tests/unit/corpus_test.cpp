// Normalization of the whole corpus through the public API: one block, valid, and the stated
// entry signature; the normalized module round-trips through the IR.
#include "glslang_module.hpp"

#include "blc/compiler.hpp"
#include "ir/binary.hpp"
#include "ir/text.hpp"

#include <catch2/catch.hpp>

#include <spirv-tools/libspirv.hpp>

namespace {

using namespace blc;

CompileResult compileQuietly(const std::string& path, const CompileOptions& options = {}) {
    std::string messages;
    CompileResult r =
        compileFile(path, options, [&](const Diagnostic& d) { messages += format(d) + "\n"; });
    INFO(messages);
    return r;
}

}  // namespace

TEST_CASE("every corpus shader normalizes to one valid block", "[normalize]") {
    auto files = test::corpusFiles();
    REQUIRE(files.size() >= 20);
    for (const std::string& style : test::styleFiles()) files.push_back(style);
    for (const std::string& file : files) {
        INFO(file);
        const CompileResult r = compileQuietly(file);
        REQUIRE(r.status == Status::Ok);
        CHECK(r.stats.blocks == 1);

        // Independently of the library's own check: validate, and look at every function.
        spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_1);
        CHECK(tools.Validate(r.spirv));
        const ir::ReadResult read = ir::readModule(r.spirv);
        REQUIRE(read.module.has_value());
        REQUIRE(read.module->functions.size() == 1);
        const ir::Function& main = read.module->functions[0];
        REQUIRE(main.blocks.size() == 1);
        for (const ir::Instruction& inst : main.blocks[0].body) {
            CHECK(inst.opcode != spv::Op::OpPhi);
            CHECK(inst.opcode != spv::Op::OpFunctionCall);
            CHECK(inst.opcode != spv::Op::OpBranchConditional);
            CHECK(inst.opcode != spv::Op::OpVariable);  // every local became an SSA value
        }
        CHECK(ir::writeModule(*read.module) == r.spirv);
    }
}

TEST_CASE("the entry signature is read from the source", "[normalize]") {
    const CompileResult vec3In2 = compileQuietly(test::sourcePath("shaders/default.glsl"));
    REQUIRE(vec3In2.status == Status::Ok);
    CHECK(vec3In2.entry.name == "shade");
    CHECK(vec3In2.entry.resultComponents == 3);
    CHECK(vec3In2.entry.parameterComponents == std::vector<unsigned>{2});

    const CompileResult withTime =
        compileQuietly(test::sourcePath("tests/corpus/normalize/29_second_time_parameter.glsl"));
    REQUIRE(withTime.status == Status::Ok);
    CHECK(withTime.entry.parameterComponents == std::vector<unsigned>{2, 1});
}

TEST_CASE("a diagnostic names the user's file and line, not the composed unit's", "[frontend]") {
    std::vector<Diagnostic> diagnostics;
    const std::string source = "#version 450\n\nfloat shade(vec2 p) {\n    return q.x;\n}\n";
    const CompileResult r = compileSource(source, "mine.glsl", {},
                                          [&](const Diagnostic& d) { diagnostics.push_back(d); });
    CHECK(r.status == Status::GlslError);
    REQUIRE_FALSE(diagnostics.empty());
    CHECK(diagnostics[0].file == "mine.glsl");
    CHECK(diagnostics[0].line == 4);
    CHECK(diagnostics[0].message.find("'q'") != std::string::npos);
}

TEST_CASE("the unroll limit is enforced at the loop's line", "[normalize]") {
    CompileOptions options;
    options.maxUnrolledInstructions = 100;
    std::vector<Diagnostic> diagnostics;
    const CompileResult r =
        compileFile(test::sourcePath("tests/corpus/normalize/14_loop_64_iterations.glsl"), options,
                    [&](const Diagnostic& d) { diagnostics.push_back(d); });
    CHECK(r.status == Status::Unsupported);
    REQUIRE(diagnostics.size() == 1);
    CHECK(diagnostics[0].message.find("than the limit of 100") != std::string::npos);
    CHECK(diagnostics[0].line > 0);
    CHECK(r.spirv.empty());
}

TEST_CASE("the step callback sees every normalization step in order", "[normalize]") {
    std::vector<std::string> steps;
    CompileOptions options;
    options.afterStep = [&](std::string_view step, const std::string& assembly) {
        steps.emplace_back(step);
        CHECK(assembly.find("OpEntryPoint") != std::string::npos);
    };
    const CompileResult r = compileFile(test::sourcePath("shaders/default.glsl"), options, {});
    REQUIRE(r.status == Status::Ok);
    REQUIRE(steps.size() > 10);
    CHECK(steps.front() == "glslang");
    CHECK(std::find(steps.begin(), steps.end(), "flatten-branches") != steps.end());
    CHECK(std::find(steps.begin(), steps.end(), "loop-unroll") != steps.end());
}

TEST_CASE("a normalized shader band-limits to the module compileFile makes", "[bandlimit]") {
    // blc tune normalizes once and band-limits each variant; the kernels must be the ones a
    // compile from the file gives, under every kind of rule choice.
    const std::vector<std::string> files = {BLC_SOURCE_DIR "/shaders/default.glsl",
                                            BLC_SOURCE_DIR "/shaders/circles_ripples.glsl",
                                            BLC_SOURCE_DIR "/tests/tune/known_best.glsl"};
    for (const std::string& file : files) {
        INFO(file);
        CompileOptions options;
        options.kernel = Kernel::Bandlimited;
        Status status = Status::Internal;
        const std::unique_ptr<NormalizedShader> normalized =
            normalizeFile(file, options, nullptr, &status);
        REQUIRE(normalized != nullptr);
        CHECK(normalized->entry().name == "shade");
        // A line with varying instructions, for one --rule-at.
        const CompileResult plain = compileQuietly(file, options);
        REQUIRE(!plain.rules.empty());
        const RuleChoice& line = plain.rules.back();
        for (const char* set : {"blc", "yb18", "li20:box", "blc:linear", "mean", "mc:4", "gh:4"}) {
            INFO(set);
            CompileOptions o = options;
            o.rules = *ruleSetFromName(set);
            // And one line under another set, as a variant file gives it.
            o.ruleAt = {{line.file, line.line, *ruleSetFromName("yb18")}};
            const CompileResult direct = compileQuietly(file, o);
            REQUIRE(direct.status == Status::Ok);
            const CompileResult fromNormalized = compileNormalized(*normalized, o, nullptr);
            REQUIRE(fromNormalized.status == Status::Ok);
            CHECK(fromNormalized.spirv == direct.spirv);
            CHECK(fromNormalized.rules.size() == direct.rules.size());
        }
    }
}

TEST_CASE("spirv-opt's passes run gathered give the module they give one by one", "[normalize]") {
    // Unwatched, consecutive spirv-opt steps run as one optimizer run; watched (a step callback),
    // one by one. The modules may number their ids differently, but hold the same instructions.
    auto opcodes = [](const CompileResult& r) {
        std::vector<spv::Op> ops;
        const ir::ReadResult read = ir::readModule(r.spirv);
        REQUIRE(read.module.has_value());
        for (const ir::Function& f : read.module->functions)
            for (const ir::Block& b : f.blocks)
                for (const ir::Instruction& inst : b.body) ops.push_back(inst.opcode);
        return ops;
    };
    // The original's normalization on the whole corpus; the band-limited kernel, whose compile
    // takes seconds for the largest programs, on two scenes and the default shader.
    std::vector<std::pair<std::string, Kernel>> cases;
    for (const std::string& file : test::corpusFiles()) cases.emplace_back(file, Kernel::Point);
    for (const char* scene : {"circles_ripples", "checkerboard_bumps", "default"})
        cases.emplace_back(BLC_SOURCE_DIR "/shaders/" + std::string(scene) + ".glsl",
                           Kernel::Bandlimited);
    for (const auto& [file, kernel] : cases) {
        INFO(file);
        CompileOptions gathered;
        gathered.kernel = kernel;
        CompileOptions oneByOne = gathered;
        std::size_t steps = 0;
        oneByOne.stepTime = [&](std::string_view, double) { ++steps; };
        const CompileResult a = compileQuietly(file, gathered);
        const CompileResult b = compileQuietly(file, oneByOne);
        REQUIRE(a.status == Status::Ok);
        REQUIRE(b.status == Status::Ok);
        CHECK(steps > 20);
        CHECK(opcodes(a) == opcodes(b));
        CHECK(a.spirv.size() == b.spirv.size());
    }
}
