// The removal of dead code from the band-limited entry (codegen/dead_code.hpp) on a hand-written
// module with what the transform leaves: two runtime calls, each argument passed through a
// variable stored once, of which only one result is read; a decorated value nothing reads; and
// a store to a variable outside the function, which is kept with all it reads.
#include "codegen/dead_code.hpp"
#include "glslang_module.hpp"
#include "ir/binary.hpp"
#include "ir/text.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace blc;

namespace {

constexpr const char* kEntry = R"(
               OpCapability Shader
               OpMemoryModel Logical GLSL450
               OpEntryPoint GLCompute %main "main"
               OpExecutionMode %main LocalSize 1 1 1
               OpName %main "main"
               OpName %unread "unread"
               OpName %square "square"
               OpName %twice "twice"
               OpDecorate %unread NoContraction
               OpDecorate %sum NoContraction
       %void = OpTypeVoid
      %float = OpTypeFloat 32
     %vfloat = OpTypeFunction %void
     %pfloat = OpTypePointer Function %float
    %pglobal = OpTypePointer Private %float
     %ffloat = OpTypeFunction %float %pfloat
    %float_2 = OpConstant %float 2
    %float_3 = OpConstant %float 3
        %out = OpVariable %pglobal Private
       %main = OpFunction %void None %vfloat
      %entry = OpLabel
          %a = OpVariable %pfloat Function
          %b = OpVariable %pfloat Function
               OpStore %a %float_2
       %read = OpFunctionCall %float %square %a
               OpStore %b %float_3
    %dropped = OpFunctionCall %float %twice %b
     %unread = OpFMul %float %dropped %read
        %sum = OpFAdd %float %read %float_3
               OpStore %out %sum
               OpReturn
               OpFunctionEnd
     %square = OpFunction %float None %ffloat
          %x = OpFunctionParameter %pfloat
   %squareIn = OpLabel
         %xv = OpLoad %float %x
         %xx = OpFMul %float %xv %xv
               OpReturnValue %xx
               OpFunctionEnd
      %twice = OpFunction %float None %ffloat
          %y = OpFunctionParameter %pfloat
    %twiceIn = OpLabel
         %yv = OpLoad %float %y
         %yy = OpFAdd %float %yv %yv
               OpReturnValue %yy
               OpFunctionEnd
)";

}  // namespace

TEST_CASE("dead code goes with the calls only it read and their variables and names", "[codegen]") {
    ir::Module module = test::assembledModule(kEntry);
    const ir::Id main = module.functions.front().id();
    // The unread product, the call only it read, that call's variable and store.
    CHECK(codegen::removeDeadCode(module, main) == 4);

    const std::vector<std::uint32_t> words = ir::writeModule(module);
    INFO(ir::disassemble(words));
    CHECK(ir::validate(words).empty());
    REQUIRE(module.functions.size() == 2);  // main and square: twice is called no more
    CHECK(module.nameOf(module.functions[1].id()) == "square");
    std::vector<spv::Op> body;
    for (const ir::Instruction& inst : module.functions.front().blocks.front().body)
        body.push_back(inst.opcode);
    using spv::Op;
    CHECK(body == std::vector<Op>{Op::OpVariable, Op::OpStore, Op::OpFunctionCall, Op::OpFAdd,
                                  Op::OpStore, Op::OpReturn});
    // The kept sum keeps its decoration; nothing names or decorates what went.
    CHECK(module.section(ir::Section::Annotation).size() == 1);
    for (const ir::Instruction& name : module.section(ir::Section::DebugName))
        CHECK(module.nameOf(name.operandWord(0)) != "unread");
    CHECK(module.nameOf(module.functions.front().id()) == "main");
    CHECK(ir::disassemble(words).find("twice") == std::string::npos);
}
