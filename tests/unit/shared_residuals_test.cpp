// Which residuals get a normal of their own (analysis/shared_residuals.hpp), on a hand-written
// straight-line function of one varying input x:
// - A = sin(x) reaches both operands of A + 2A through affine instructions;
// - B = cos(x) reaches both operands of B + exp(B) and of B * sqrt(B + 1) only through the smooth
//   exp and sqrt, so it is shared at more instructions than A, and comes before A in the body;
// - K = sin(x + 1) reaches K + floor(K) only through floor, which is not followed;
// - M = cos(x + 1) is read twice by min(M, M), and X = x * x by dot(X, X)'s square: only M is
//   shared.
#include "analysis/shared_residuals.hpp"
#include "glslang_module.hpp"
#include "rules/glsl_functions.hpp"

#include <catch2/catch.hpp>

using namespace blc;

namespace {

constexpr const char* kFunction = R"(
               OpCapability Shader
          %1 = OpExtInstImport "GLSL.std.450"
               OpMemoryModel Logical GLSL450
               OpEntryPoint GLCompute %main "main" %input
               OpExecutionMode %main LocalSize 1 1 1
               OpDecorate %block Block
               OpMemberDecorate %block 0 Offset 0
               OpDecorate %input DescriptorSet 0
               OpDecorate %input Binding 0
       %void = OpTypeVoid
      %float = OpTypeFloat 32
        %int = OpTypeInt 32 1
      %block = OpTypeStruct %float
     %pblock = OpTypePointer StorageBuffer %block
     %pfloat = OpTypePointer StorageBuffer %float
      %input = OpVariable %pblock StorageBuffer
     %vfloat = OpTypeFunction %void
      %int_0 = OpConstant %int 0
    %float_1 = OpConstant %float 1
    %float_2 = OpConstant %float 2
       %main = OpFunction %void None %vfloat
      %entry = OpLabel
    %pointer = OpAccessChain %pfloat %input %int_0
          %x = OpLoad %float %pointer
          %b = OpExtInst %float %1 Cos %x
      %expB = OpExtInst %float %1 Exp %b
     %bSum = OpFAdd %float %b %expB
     %bOne = OpFAdd %float %b %float_1
    %sqrtB = OpExtInst %float %1 Sqrt %bOne
 %bProduct = OpFMul %float %b %sqrtB
          %a = OpExtInst %float %1 Sin %x
     %twoA = OpFMul %float %float_2 %a
     %aSum = OpFAdd %float %a %twoA
    %xPlus = OpFAdd %float %x %float_1
          %k = OpExtInst %float %1 Sin %xPlus
     %kCell = OpExtInst %float %1 Floor %k
     %kSum = OpFAdd %float %k %kCell
          %m = OpExtInst %float %1 Cos %xPlus
      %minM = OpExtInst %float %1 FMin %m %m
     %xx = OpFMul %float %x %x
    %square = OpFMul %float %xx %xx
               OpReturn
               OpFunctionEnd
)";

struct Analysed {
    ir::Module module;
    std::unordered_set<ir::Id> varying;  // every value of the body but the input's pointer
};

Analysed analysed() {
    Analysed a{test::assembledModule(kFunction), {}};
    for (const ir::Instruction& inst : a.module.functions.front().blocks.front().body)
        if (inst.opcode != spv::Op::OpAccessChain && inst.result != 0)
            a.varying.insert(inst.result);
    return a;
}

}  // namespace

TEST_CASE("residuals shared along affine paths come before those shared through smooth ones",
          "[analysis]") {
    Analysed a = analysed();
    const ir::Function& main = a.module.functions.front();
    auto valueAt = [&](std::size_t index) { return main.blocks.front().body.at(index).result; };
    // The body in kFunction's order: access chain, x, B, exp B, ..., A at 8, K at 12, M at 15.
    const ir::Id b = valueAt(2);
    const ir::Id aValue = valueAt(8);
    const ir::Id k = valueAt(12);
    const ir::Id m = valueAt(15);
    const auto all = analysis::sharedResiduals(a.module, main, a.varying, 16, rules::glslFacts);
    CHECK(all.count(b) == 1);
    CHECK(all.count(aValue) == 1);
    CHECK(all.count(m) == 1);
    CHECK(all.count(k) == 0);
    // Numbered in the order of the body; the square's x x and the exp, sqrt and floor results
    // share nothing.
    CHECK(all.size() == 3);
    CHECK(all.at(b) < all.at(aValue));
    CHECK(all.at(aValue) < all.at(m));
    // With one normal: an affine path's A (or M) before B, though B is shared at more
    // instructions and earlier.
    const auto one = analysis::sharedResiduals(a.module, main, a.varying, 1, rules::glslFacts);
    CHECK(one.size() == 1);
    CHECK(one.count(aValue) == 1);
}
