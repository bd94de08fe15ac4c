// Normalization: glslang's module to one straight-line SSA function (docs/architecture.md).
#pragma once

#include "frontend/normalize/step.hpp"

namespace blc::frontend {

Status normalize(ir::Module& module, const CompileOptions& options, const DiagnosticConsumer& sink);

}  // namespace blc::frontend
