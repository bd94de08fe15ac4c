// Timing side by side (Evaluator::timeSideBySide): a median per kernel, in the order given, for
// the original and a sampled kernel together, and a refusal with a diagnostic for a sampled
// kernel given no samples. The times themselves are the bench's to compare, not a test's.
#include "lavapipe.hpp"

#include <catch2/catch.hpp>

#include <cmath>

namespace {

using namespace blc;

const char* const kShader = "float shade(vec2 p) { return step(0.5, fract(p.x / 7.0)); }";

CompileResult kernelOf(Kernel kernel) {
    CompileOptions options;
    options.kernel = kernel;
    return test::compileSourceOrFail(kShader, options);
}

TEST_CASE("timing side by side: a median per kernel, in order", "[timing]") {
    const CompileResult original = kernelOf(Kernel::Point);
    const CompileResult supersampled = kernelOf(Kernel::SampleMean);
    const std::vector<float> inputs = pixelInputs(16, 8, 0.5F);
    const TimedKernel kernels[] = {{&original, 0}, {&supersampled, 4}, {&original, 0}};
    std::vector<double> seconds;
    std::vector<Diagnostic> messages;
    REQUIRE(test::lavapipe().timeSideBySide(kernels, inputs, 3, &seconds, [&](const Diagnostic& d) {
        messages.push_back(d);
    }) == Status::Ok);
    CHECK(messages.empty());
    REQUIRE(seconds.size() == 3);
    for (const double s : seconds) CHECK((std::isfinite(s) && s > 0.0));
}

TEST_CASE("timing side by side: a sampled kernel needs samples", "[timing]") {
    const CompileResult supersampled = kernelOf(Kernel::SampleMean);
    const std::vector<float> inputs = pixelInputs(4, 4, 0.5F);
    const TimedKernel kernels[] = {{&supersampled, 0}};
    std::vector<double> seconds;
    std::vector<Diagnostic> messages;
    CHECK(test::lavapipe().timeSideBySide(kernels, inputs, 3, &seconds, [&](const Diagnostic& d) {
        messages.push_back(d);
    }) == Status::Internal);
    REQUIRE(messages.size() == 1);
    CHECK(messages[0].message.find("samples") != std::string::npos);
    CHECK(seconds.empty());
}

}  // namespace
