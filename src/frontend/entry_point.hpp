// The entry function in glslang's AST: its signature and the calls reachable from it.
#pragma once

#include "blc/compiler.hpp"

#include <glslang/MachineIndependent/localintermediate.h>

namespace blc::frontend {

// Also resolves the names of the smoothed parameters (`smooth`; empty: the first parameter).
Status analyzeEntry(glslang::TIntermediate& ast, const std::string& entryName,
                    const std::string& userFile, const std::vector<std::string>& smooth,
                    EntrySignature* entry, const DiagnosticConsumer& sink);

}  // namespace blc::frontend
