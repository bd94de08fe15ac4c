// The band-limited variant: the normalized kernel of Kernel::Bandlimited rewritten into mean and
// variance code, the runtime linked in and inlined.
#pragma once

#include "blc/compiler.hpp"
#include "ir/module.hpp"

namespace blc::codegen {

// Returns Unsupported after listing every varying instruction without a rule, at its line.
// `choices` receives what was done with each varying instruction.
Status bandlimit(ir::Module& module, const CompileOptions& options, const EntrySignature& entry,
                 const DiagnosticConsumer& sink, std::vector<RuleChoice>* choices);

}  // namespace blc::codegen
