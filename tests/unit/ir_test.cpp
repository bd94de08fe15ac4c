// The SPIR-V IR: exact round trips, the builder, def-use.
#include "glslang_module.hpp"

#include "ir/binary.hpp"
#include "ir/builder.hpp"
#include "ir/def_use.hpp"
#include "ir/glsl_std_450_names.hpp"
#include "ir/text.hpp"

#include <catch2/catch.hpp>

namespace {

using namespace blc;

// A small hand-written module: main computes (x + 1.0) * x and stores nothing.
const char* kSmallModule = R"(
               OpCapability Shader
               OpMemoryModel Logical GLSL450
               OpEntryPoint GLCompute %main "main"
               OpExecutionMode %main LocalSize 1 1 1
          %1 = OpString "small.glsl"
               OpName %main "main"
       %void = OpTypeVoid
          %3 = OpTypeFunction %void
      %float = OpTypeFloat 32
    %float_1 = OpConstant %float 1
    %float_2 = OpConstant %float 2
       %main = OpFunction %void None %3
          %5 = OpLabel
               OpLine %1 7 3
          %6 = OpFAdd %float %float_2 %float_1
          %7 = OpFMul %float %6 %float_2
               OpNoLine
               OpReturn
               OpFunctionEnd
)";

ir::Module readSmall() { return test::assembledModule(kSmallModule); }

// `words` without the OpLines that another OpLine or OpNoLine follows at once: they locate no
// instruction, so the IR does not keep them.
std::vector<std::uint32_t> withoutSupersededLines(const std::vector<std::uint32_t>& words) {
    constexpr std::size_t kHeaderWords = 5;
    auto opcode = [&](std::size_t i) { return static_cast<spv::Op>(words[i] & 0xffff); };
    std::vector<std::uint32_t> kept(words.begin(), words.begin() + kHeaderWords);
    for (std::size_t i = kHeaderWords; i < words.size();) {
        const std::size_t next = i + (words[i] >> 16);
        const bool superseded =
            opcode(i) == spv::Op::OpLine && next < words.size() &&
            (opcode(next) == spv::Op::OpLine || opcode(next) == spv::Op::OpNoLine);
        if (!superseded) kept.insert(kept.end(), words.begin() + i, words.begin() + next);
        i = next;
    }
    return kept;
}

}  // namespace

TEST_CASE("every corpus module round-trips word for word", "[ir]") {
    for (const std::string& file : test::corpusFiles()) {
        INFO(file);
        const std::vector<std::uint32_t> original =
            withoutSupersededLines(test::glslangModule(file));
        const ir::ReadResult read = ir::readModule(original);
        REQUIRE(read.module.has_value());
        const std::vector<std::uint32_t> written = ir::writeModule(*read.module);
        CHECK(written == original);
        CHECK(ir::disassemble(written) == ir::disassemble(original));
        CHECK(ir::validate(written).empty());
    }
}

TEST_CASE("the reader keeps source positions per instruction", "[ir]") {
    ir::Module m = readSmall();
    REQUIRE(m.functions.size() == 1);
    const ir::Block& block = m.functions[0].blocks.at(0);
    REQUIRE(block.body.size() == 3);
    CHECK(block.body[0].opcode == spv::Op::OpFAdd);
    CHECK(block.body[0].loc.line == 7);
    CHECK(block.body[0].loc.column == 3);
    CHECK(m.stringOf(block.body[0].loc.file) == "small.glsl");
    CHECK(block.body[0].explicitLine);
    CHECK(block.body[1].loc.line == 7);  // inherited from the same OpLine
    CHECK_FALSE(block.body[1].explicitLine);
    CHECK_FALSE(block.body[2].loc.valid());  // after OpNoLine
    CHECK(m.nameOf(m.functions[0].id()) == "main");
}

TEST_CASE("the reader refuses what is not SPIR-V", "[ir]") {
    const ir::ReadResult read = ir::readModule({1, 2, 3, 4, 5, 6});
    CHECK_FALSE(read.module.has_value());
    CHECK_FALSE(read.error.empty());
}

TEST_CASE("the builder gives fresh ids and never duplicates types or constants", "[ir]") {
    ir::Module m = readSmall();
    ir::Builder b(m);
    const std::uint32_t bound = m.bound;
    const std::size_t globals = m.section(ir::Section::Global).size();

    const ir::Id existingFloat = b.typeFloat(32);
    CHECK(m.section(ir::Section::Global).size() == globals);  // found, not added
    CHECK(b.constantFloat(1.0f) == b.constantFloat(1.0f));
    CHECK(m.section(ir::Section::Global).size() == globals);  // 1.0 was already there
    const ir::Id half = b.constantFloat(0.5f);
    CHECK(half >= bound);
    CHECK(b.constantFloat(0.5f) == half);
    CHECK(b.constantFloat(-0.5f) != half);
    const ir::Id v3 = b.typeVector(existingFloat, 3);
    CHECK(b.typeVector(existingFloat, 3) == v3);
    CHECK(b.typeVector(existingFloat, 2) != v3);
    CHECK(b.constantBool(true) != b.constantBool(false));
    CHECK(b.constantInt(-1) != b.constantUInt(0xffffffffu));  // same bits, other type

    const ir::Instruction add =
        b.make(spv::Op::OpFAdd, existingFloat, {ir::id(half), ir::id(half)});
    CHECK(add.result != 0);
    CHECK(add.result == m.bound - 1);
    const ir::Instruction ret = b.make(spv::Op::OpReturn, 0, {});
    CHECK(ret.result == 0);

    // What the builder added still makes a valid module.
    m.functions[0].blocks[0].body.insert(m.functions[0].blocks[0].body.begin(), add);
    CHECK(ir::validate(ir::writeModule(m)).empty());
}

TEST_CASE("def-use finds definitions and uses, and rewrites uses", "[ir]") {
    ir::Module m = readSmall();
    ir::Block& block = m.functions[0].blocks[0];
    const ir::Id add = block.body[0].result;
    const ir::Id mul = block.body[1].result;
    const ir::Id two = block.body[0].operandWord(0);
    ir::DefUse du(m);
    REQUIRE(du.def(add) == &block.body[0]);
    REQUIRE(du.uses(add).size() == 1);
    CHECK(du.uses(add)[0] == &block.body[1]);
    CHECK(du.uses(two).size() == 2);  // both instructions use 2.0
    CHECK(du.uses(mul).empty());

    du.replaceAllUses(add, two);
    CHECK(block.body[1].operandWord(0) == two);
    CHECK(du.uses(add).empty());
    CHECK(du.uses(two).size() == 2);
}

TEST_CASE("literal strings pack as SPIR-V specifies", "[ir]") {
    const auto words = ir::encodeString("main");
    REQUIRE(words.size() == 2);  // 4 bytes and a word for the terminating NUL
    CHECK(words[0].value == 0x6e69616du);
    CHECK(words[1].value == 0u);
    CHECK(ir::decodeString(words) == "main");
    CHECK(ir::decodeString(ir::encodeString("abc")) == "abc");
    CHECK(ir::decodeString(ir::encodeString("")) == "");
}

TEST_CASE("GLSL.std.450 names come from the grammar", "[ir]") {
    CHECK(std::string(ir::glslStd450Name(13)) == "Sin");  // numbers as GLSL.std.450.h defines them
    CHECK(std::string(ir::glslStd450Name(50)) == "Fma");
    CHECK(std::string(ir::glslStd450Name(1)) == "Round");
    CHECK(ir::glslStd450Name(0) == nullptr);
    CHECK(ir::glslStd450Name(100000) == nullptr);
}
