// The exported function, linked with spirv-link into a host kernel written by hand, computes on
// lavapipe what the band-limited kernel computes: the export changes where the inputs come
// from, not the arithmetic.
#include "ir/text.hpp"
#include "lavapipe.hpp"

#include <catch2/catch.hpp>
#include <spirv-tools/linker.hpp>
#include <spirv-tools/optimizer.hpp>

#include <cmath>

namespace {

using namespace blc;

const char* const kShader = "float shade(float x, float t) { return sin(t * x) + fract(x); }";

// A compute kernel with the band-limited kernel's layout (per point x, t, then Var x; results
// mean, variance) that calls the imported shade_bl(mean, variance, t, out variance).
const char* const kHost = R"(
               OpCapability Shader
               OpCapability Linkage
               OpMemoryModel Logical GLSL450
               OpEntryPoint GLCompute %main "main" %gid
               OpExecutionMode %main LocalSize 64 1 1
               OpDecorate %gid BuiltIn GlobalInvocationId
               OpDecorate %floats ArrayStride 4
               OpDecorate %Inputs Block
               OpMemberDecorate %Inputs 0 Offset 0
               OpDecorate %Results Block
               OpMemberDecorate %Results 0 Offset 0
               OpDecorate %in DescriptorSet 0
               OpDecorate %in Binding 0
               OpDecorate %out DescriptorSet 0
               OpDecorate %out Binding 1
               OpDecorate %shade_bl LinkageAttributes "shade_bl" Import
       %void = OpTypeVoid
     %action = OpTypeFunction %void
      %float = OpTypeFloat 32
       %uint = OpTypeInt 32 0
      %uint3 = OpTypeVector %uint 3
   %uint3_in = OpTypePointer Input %uint3
        %gid = OpVariable %uint3_in Input
     %floats = OpTypeRuntimeArray %float
     %Inputs = OpTypeStruct %floats
    %Results = OpTypeStruct %floats
  %inputs_sb = OpTypePointer StorageBuffer %Inputs
 %results_sb = OpTypePointer StorageBuffer %Results
         %in = OpVariable %inputs_sb StorageBuffer
        %out = OpVariable %results_sb StorageBuffer
   %float_sb = OpTypePointer StorageBuffer %float
   %float_fn = OpTypePointer Function %float
   %smoothed = OpTypeFunction %float %float %float %float %float_fn
     %uint_0 = OpConstant %uint 0
     %uint_1 = OpConstant %uint 1
     %uint_2 = OpConstant %uint 2
     %uint_3 = OpConstant %uint 3
   %shade_bl = OpFunction %float None %smoothed
     %mean_p = OpFunctionParameter %float
      %var_p = OpFunctionParameter %float
        %t_p = OpFunctionParameter %float
      %out_p = OpFunctionParameter %float_fn
               OpFunctionEnd
       %main = OpFunction %void None %action
      %entry = OpLabel
   %variance = OpVariable %float_fn Function
        %ids = OpLoad %uint3 %gid
      %point = OpCompositeExtract %uint %ids 0
         %at = OpIMul %uint %point %uint_3
       %at_x = OpAccessChain %float_sb %in %uint_0 %at
          %x = OpLoad %float %at_x
       %at_1 = OpIAdd %uint %at %uint_1
       %at_t = OpAccessChain %float_sb %in %uint_0 %at_1
          %t = OpLoad %float %at_t
       %at_2 = OpIAdd %uint %at %uint_2
       %at_v = OpAccessChain %float_sb %in %uint_0 %at_2
          %v = OpLoad %float %at_v
       %mean = OpFunctionCall %float %shade_bl %x %v %t %variance
     %spread = OpLoad %float %variance
   %out_mean = OpIMul %uint %point %uint_2
  %to_mean = OpAccessChain %float_sb %out %uint_0 %out_mean
               OpStore %to_mean %mean
    %out_var = OpIAdd %uint %out_mean %uint_1
     %to_var = OpAccessChain %float_sb %out %uint_0 %out_var
               OpStore %to_var %spread
               OpReturn
               OpFunctionEnd
)";

}  // namespace

TEST_CASE("the exported function linked into a host computes the band-limited kernel",
          "[lavapipe]") {
    CompileOptions options;
    options.kernel = Kernel::Bandlimited;
    options.exactArithmetic = true;  // the same arithmetic, whatever the driver fuses
    const CompileResult kernel = test::compileSourceOrFail(kShader, options);
    options.exportFunction = true;
    options.outputVariance = true;
    const CompileResult library = test::compileSourceOrFail(kShader, options);

    std::string error;
    const std::optional<std::vector<std::uint32_t>> host = ir::assemble(kHost, &error);
    REQUIRE(host);
    // spirv-link does not renumber the ids in OpLine (SPIRV-Tools issue 5747): the library's
    // line information goes first, as `spirv-opt --strip-debug` does.
    std::vector<std::uint32_t> stripped;
    spvtools::Optimizer strip(SPV_ENV_UNIVERSAL_1_3);
    strip.RegisterPass(spvtools::CreateStripDebugInfoPass());
    REQUIRE(strip.Run(library.spirv.data(), library.spirv.size(), &stripped));
    std::vector<std::uint32_t> linked;
    const spvtools::Context context(SPV_ENV_VULKAN_1_1);
    REQUIRE(spvtools::Link(context, {*host, stripped}, &linked) == SPV_SUCCESS);
    INFO(ir::disassemble(linked));
    const std::string invalid = ir::validate(linked);
    INFO(invalid);
    REQUIRE(invalid.empty());

    std::vector<float> inputs;
    for (int i = 0; i < 64; ++i)
        inputs.insert(inputs.end(), {0.37F * static_cast<float>(i) - 5.0F, 1.5F,
                                     static_cast<float>(std::pow(10.0, i % 8 - 5))});
    CompileResult hosted = kernel;
    hosted.spirv = linked;
    const std::vector<float> expected = test::evaluateOrFail(kernel, inputs);
    const std::vector<float> values = test::evaluateOrFail(hosted, inputs);
    REQUIRE(values.size() == expected.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
        INFO(i);
        CHECK(values[i] == expected[i]);
    }
}
