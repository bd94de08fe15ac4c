// Normalization: glslang's module to one straight-line SSA function (architecture.md).
#pragma once

#include "frontend/normalize/step.hpp"

namespace blc::frontend {

// The step names in order, as --print-after-all labels them.
std::vector<std::string> normalizationSteps();

Status normalize(ir::Module& module, const CompileOptions& options, const DiagnosticConsumer& sink);

}  // namespace blc::frontend
