// The entry function in glslang's AST: its signature and the calls reachable from it.
#pragma once

#include "blc/compiler.hpp"

#include <glslang/MachineIndependent/localintermediate.h>

namespace blc::frontend {

Status analyzeEntry(glslang::TIntermediate& ast, const std::string& entryName,
                    const std::string& userFile, EntrySignature* entry,
                    const DiagnosticConsumer& sink);

}  // namespace blc::frontend
