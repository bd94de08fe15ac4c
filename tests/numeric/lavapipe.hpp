// The one evaluator the numeric tests share (opening a Vulkan device costs tens of
// milliseconds), and compile/evaluate helpers that fail the test with blc's diagnostics.
#pragma once

#include "blc/compiler.hpp"
#include "blc/evaluate.hpp"

#include <span>
#include <string>
#include <vector>

namespace blc::test {

Evaluator& lavapipe();

CompileResult compileOrFail(const std::string& path, const CompileOptions& options);
CompileResult compileSourceOrFail(const std::string& source, const CompileOptions& options);

// Whether two results are the same value: equal, or both NaN (whose bits may differ).
bool sameResult(float a, float b);

// Options for a sampled kernel.
EvalOptions sampling(unsigned samples, std::uint64_t seed);

// The kernel's values at `inputs` (see Evaluation::values).
std::vector<float> evaluateOrFail(const CompileResult& kernel, std::span<const float> inputs,
                                  const EvalOptions& options = {});

// 64 points of a function of `smoothed` smoothed components, then `other` deterministic ones:
// means over several periods (from -5 in steps of 0.37, each component 1.3 on), variances from
// 1e-5 to 100 (each component three decades on). The band-limited kernel's layout.
std::vector<float> spreadInputs(unsigned smoothed, unsigned other = 0);

}  // namespace blc::test
