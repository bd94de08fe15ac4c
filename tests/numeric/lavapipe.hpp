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

// Options for a sampled kernel.
EvalOptions sampling(unsigned samples, std::uint64_t seed);

// The kernel's values at `inputs` (see Evaluation::values).
std::vector<float> evaluateOrFail(const CompileResult& kernel, std::span<const float> inputs,
                                  const EvalOptions& options = {});

}  // namespace blc::test
