// The exported function, linked with spirv-link into a host kernel written by hand, computes on
// lavapipe what the band-limited kernel computes: the export changes where the inputs come
// from, not the arithmetic.
#include "ir/text.hpp"
#include "lavapipe.hpp"

#include <catch2/catch.hpp>
#include <spirv-tools/linker.hpp>
#include <spirv-tools/optimizer.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace {

using namespace blc;

const char* const kShader = "float shade(float x, float t) { return sin(t * x) + fract(x); }";

// The host kernels' shared declarations: a compute entry, its input and result buffers, and
// the import of shade_bl.
const std::string kHostHeader = R"(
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
)";

// A compute kernel with the band-limited kernel's layout (per point x, t, then Var x; results
// mean, variance) that calls the imported shade_bl(mean, variance, t, out variance).
const std::string kHost = kHostHeader + R"(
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

// The SPIR-V type of `n` floats: float or vecN.
std::string floats(unsigned n) { return n == 1 ? "%float" : "%v" + std::to_string(n) + "float"; }

// A host kernel with the band-limited kernel's layout for an entry T shade(S p), S of `in` floats
// and T of `out` (per point p's means, then its variances; results the mean, then the
// variance), that calls the imported T shade_bl(S mean, S variance) or, with `outputVariance`,
// shade_bl(S mean, S variance, out T variance). Without it the variances written are 0.
std::string hostKernel(unsigned in, unsigned out, bool outputVariance) {
    std::ostringstream a;
    a << kHostHeader << R"(
    %float_0 = OpConstant %float 0
)";
    for (unsigned n = 2; n <= 4; ++n)
        if (n == in || n == out) a << floats(n) << " = OpTypeVector %float " << n << "\n";
    for (unsigned k = 0; k <= 8; ++k) a << "%uint_" << k << " = OpConstant %uint " << k << "\n";
    const std::string s = floats(in);
    const std::string t = floats(out);
    a << "%result_fn = OpTypePointer Function " << t << "\n"
      << "%smoothed = OpTypeFunction " << t << ' ' << s << ' ' << s
      << (outputVariance ? " %result_fn" : "") << "\n"
      << "%shade_bl = OpFunction " << t << " None %smoothed\n"
      << "%mean_p = OpFunctionParameter " << s << "\n"
      << "%var_p = OpFunctionParameter " << s << "\n"
      << (outputVariance ? "%out_p = OpFunctionParameter %result_fn\n" : "") << "OpFunctionEnd\n"
      << "%main = OpFunction %void None %action\n%entry = OpLabel\n"
      << "%variance = OpVariable %result_fn Function\n"
      << "%ids = OpLoad %uint3 %gid\n%point = OpCompositeExtract %uint %ids 0\n"
      << "%at = OpIMul %uint %point %uint_" << 2 * in << "\n";
    for (unsigned k = 0; k < 2 * in; ++k)
        a << "%at_" << k << " = OpIAdd %uint %at %uint_" << k << "\n%in_" << k
          << " = OpAccessChain %float_sb %in %uint_0 %at_" << k << "\n%x_" << k
          << " = OpLoad %float %in_" << k << "\n";
    for (const char* part : {"mean", "var"}) {
        const unsigned first = part[0] == 'm' ? 0 : in;
        a << '%' << part << "_in = ";
        if (in == 1) {
            a << "OpCopyObject %float %x_" << first << "\n";
            continue;
        }
        a << "OpCompositeConstruct " << s;
        for (unsigned k = 0; k < in; ++k) a << " %x_" << first + k;
        a << "\n";
    }
    a << "%mean = OpFunctionCall " << t << " %shade_bl %mean_in %var_in"
      << (outputVariance ? " %variance" : "") << "\n"
      << "%spread = OpLoad " << t << " %variance\n"
      << "%base = OpIMul %uint %point %uint_" << 2 * out << "\n";
    for (unsigned c = 0; c < 2 * out; ++c) {
        const bool mean = c < out;
        const std::string from = mean ? "%mean" : "%spread";
        const std::string value = "%r_" + std::to_string(c);
        if (!mean && !outputVariance)
            a << value << " = OpCopyObject %float %float_0\n";
        else if (out == 1)
            a << value << " = OpCopyObject %float " << from << "\n";
        else
            a << value << " = OpCompositeExtract %float " << from << ' ' << c % out << "\n";
        a << "%o_" << c << " = OpIAdd %uint %base %uint_" << c << "\n%to_" << c
          << " = OpAccessChain %float_sb %out %uint_0 %o_" << c << "\nOpStore %to_" << c << ' '
          << value << "\n";
    }
    a << "OpReturn\nOpFunctionEnd\n";
    return a.str();
}

// `library` (an exported function) linked into the host kernel `hostText`, validated.
std::vector<std::uint32_t> linkIntoHost(const std::string& hostText, const CompileResult& library) {
    std::string error;
    const std::optional<std::vector<std::uint32_t>> host = ir::assemble(hostText, &error);
    INFO(hostText << error);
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
    return linked;
}

// The exported function of `shader`, linked into the host kernel `hostText`, on the
// band-limited kernel's inputs: its values, and the kernel's own.
struct Hosted {
    std::vector<float> values;
    std::vector<float> expected;
};
Hosted runHosted(const char* shader, const std::string& hostText, bool outputVariance,
                 const std::vector<float>& inputs) {
    CompileOptions options;
    options.kernel = Kernel::Bandlimited;
    options.exactArithmetic = true;  // the same arithmetic, whatever the driver fuses
    const CompileResult kernel = test::compileSourceOrFail(shader, options);
    options.exportFunction = true;
    options.outputVariance = outputVariance;
    const CompileResult library = test::compileSourceOrFail(shader, options);
    CompileResult hosted = kernel;
    hosted.spirv = linkIntoHost(hostText, library);
    Hosted result;
    result.expected = test::evaluateOrFail(kernel, inputs);
    result.values = test::evaluateOrFail(hosted, inputs);
    REQUIRE(result.values.size() == result.expected.size());
    return result;
}

// The same through hostKernel(in, out, outputVariance).
Hosted linkAndRun(const char* shader, unsigned in, unsigned out, bool outputVariance,
                  const std::vector<float>& inputs) {
    return runHosted(shader, hostKernel(in, out, outputVariance), outputVariance, inputs);
}

}  // namespace

TEST_CASE("the exported function linked into a host computes the band-limited kernel",
          "[lavapipe]") {
    std::vector<float> inputs;
    for (int i = 0; i < 64; ++i)
        inputs.insert(inputs.end(), {0.37F * static_cast<float>(i) - 5.0F, 1.5F,
                                     static_cast<float>(std::pow(10.0, i % 8 - 5))});
    const Hosted run = runHosted(kShader, kHost, true, inputs);
    for (std::size_t i = 0; i < run.values.size(); ++i) {
        INFO(i);
        CHECK(run.values[i] == run.expected[i]);
    }
}

// Without --output-variance the export returns the mean alone: the kernel's means, bitwise.
TEST_CASE("the exported function without an output variance computes the kernel's means",
          "[lavapipe]") {
    const char* const shader =
        "vec2 shade(vec2 p) { return vec2(sin(p.x) * 3.0, fract(p.y) + p.y * p.y); }";
    const Hosted run = linkAndRun(shader, 2, 2, false, test::spreadInputs(2));
    for (std::size_t i = 0; i < run.values.size(); i += 4) {
        INFO(i);
        CHECK(run.values[i] == run.expected[i]);
        CHECK(run.values[i + 1] == run.expected[i + 1]);
    }
}

// With --output-variance, vector results write every component's variance through the pointer.
// Each result component here depends on one input component: see the next test for more.
TEST_CASE("the exported function writes the variance of every component of a vector result",
          "[lavapipe]") {
    struct Case {
        const char* shader;
        unsigned in;
        unsigned out;
    };
    const Case cases[] = {
        {"vec3 shade(vec2 p) { return vec3(sin(p.x) * 2.0, fract(p.y), p.x * p.x); }", 2, 3},
        {"vec4 shade(vec4 p) { return vec4(p.w * p.w, cos(p.y), abs(p.x), p.z + 1.0); }", 4, 4},
        {"vec2 shade(float x) { return vec2(sin(x), x * x); }", 1, 2},
    };
    for (const Case& c : cases) {
        INFO(c.shader);
        const Hosted run = linkAndRun(c.shader, c.in, c.out, true, test::spreadInputs(c.in));
        for (std::size_t i = 0; i < run.values.size(); ++i) {
            INFO(i);
            CHECK(run.values[i] == run.expected[i]);
        }
        // The variances are there to compare: not all 0.
        float largest = 0.0F;
        for (std::size_t i = 0; i < run.values.size(); ++i)
            if (i % (2 * c.out) >= c.out) largest = std::max(largest, run.values[i]);
        CHECK(largest > 0.0F);
    }
}

// The kernel takes the components of a vector parameter as independent normals, and so must
// the export: numbered as one, p.x p.y would get a covariance sqrt(vx vy) in its mean.
TEST_CASE("the exported function takes the components of a vector parameter as independent",
          "[lavapipe]") {
    const char* const shader = "vec2 shade(vec2 p) { return vec2(p.x * p.y, sin(p.x) * p.y); }";
    const Hosted run = linkAndRun(shader, 2, 2, true, test::spreadInputs(2));
    for (std::size_t i = 0; i < run.values.size(); ++i) {
        INFO(i);
        CHECK(run.values[i] == run.expected[i]);
    }
}
