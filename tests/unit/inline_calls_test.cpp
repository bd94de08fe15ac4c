// The inliner of the band-limited entry (codegen/inline_calls.hpp) on a hand-written module
// that has what the runtime's functions and the rules' calls bring: an argument passed through
// a variable stored once, a callee with a selection, a phi naming the callee's entry block and a
// local variable, and a caller block split at the call whose successor's phi names it.
#include "codegen/inline_calls.hpp"
#include "glslang_module.hpp"
#include "ir/binary.hpp"
#include "ir/text.hpp"

#include <catch2/catch.hpp>

using namespace blc;

namespace {

constexpr const char* kCaller = R"(
               OpCapability Shader
               OpMemoryModel Logical GLSL450
               OpEntryPoint GLCompute %main "main"
               OpExecutionMode %main LocalSize 1 1 1
               OpName %main "main"
               OpName %abs "abs"
       %void = OpTypeVoid
      %float = OpTypeFloat 32
       %bool = OpTypeBool
     %vfloat = OpTypeFunction %void
     %pfloat = OpTypePointer Function %float
     %ffloat = OpTypeFunction %float %pfloat
    %float_0 = OpConstant %float 0
    %float_2 = OpConstant %float 2
       %main = OpFunction %void None %vfloat
      %entry = OpLabel
   %argument = OpVariable %pfloat Function
               OpStore %argument %float_2
     %result = OpFunctionCall %float %abs %argument
   %positive = OpFOrdGreaterThan %bool %result %float_0
               OpSelectionMerge %merge None
               OpBranchConditional %positive %then %merge
       %then = OpLabel
    %doubled = OpFAdd %float %result %result
               OpBranch %merge
      %merge = OpLabel
      %value = OpPhi %float %result %entry %doubled %then
               OpReturn
               OpFunctionEnd
        %abs = OpFunction %float None %ffloat
          %x = OpFunctionParameter %pfloat
   %absEntry = OpLabel
    %scratch = OpVariable %pfloat Function
         %xv = OpLoad %float %x
               OpStore %scratch %xv
   %negative = OpFOrdLessThan %bool %xv %float_0
               OpSelectionMerge %absMerge None
               OpBranchConditional %negative %absNegate %absMerge
  %absNegate = OpLabel
         %sv = OpLoad %float %scratch
         %nx = OpFNegate %float %sv
               OpBranch %absMerge
   %absMerge = OpLabel
          %r = OpPhi %float %nx %absNegate %xv %absEntry
               OpReturnValue %r
               OpFunctionEnd
)";

}  // namespace

TEST_CASE("the inliner copies each callee into the caller in one valid function", "[codegen]") {
    ir::Module module = test::assembledModule(kCaller);
    const ir::Id main = module.functions.front().id();
    codegen::inlineCalls(module, main);

    const std::vector<std::uint32_t> inlined = ir::writeModule(module);
    INFO(ir::disassemble(inlined));
    // The validator checks each phi's parents, dominance and the variables' place.
    CHECK(ir::validate(inlined).empty());
    REQUIRE(module.functions.size() == 1);  // the callee removed
    CHECK(module.nameOf(main) == "main");
    unsigned variables = 0;
    unsigned stores = 0;
    for (const ir::Block& b : module.functions.front().blocks)
        for (const ir::Instruction& inst : b.body) {
            CHECK(inst.opcode != spv::Op::OpFunctionCall);
            variables += inst.opcode == spv::Op::OpVariable ? 1 : 0;
            stores += inst.opcode == spv::Op::OpStore ? 1 : 0;
        }
    // The argument's variable and store are gone (the callee reads 2.0 itself); the callee's
    // own variable stays, moved to the entry block, with its store.
    CHECK(variables == 1);
    CHECK(stores == 1);
    // The callee's blocks between the caller's: the caller's entry, the callee's negation, its
    // merge (which goes on with the caller's code), the caller's then and merge.
    CHECK(module.functions.front().blocks.size() == 5);
}
