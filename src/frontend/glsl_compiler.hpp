// Driving glslang: parse, find the entry function, link, emit SPIR-V with OpLine.
#pragma once

#include "blc/compiler.hpp"
#include "frontend/source_index.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace blc::frontend {

struct GlslInput {
    std::string text;      // the composed translation unit
    std::string userFile;  // the shader's own file, for messages that carry no position
    const CompileOptions* options = nullptr;
    SourceIndex* sources = nullptr;  // where the included files' texts go
    bool keepUncalled = false;       // keep functions nothing calls (for the runtime library)
};

// Parses without linking and checks the entry function against the shader contract (README.md,
// "The shader contract"): its signature, and that no recursion is reachable from it.
Status findEntry(const GlslInput& input, EntrySignature* entry,
                 std::vector<std::string>* dependencies, const DiagnosticConsumer& sink);

// Compiles the composed source (with its wrapper main) to a Vulkan 1.1 compute module.
Status generateSpirv(const GlslInput& input, std::vector<std::uint32_t>* spirv,
                     const DiagnosticConsumer& sink);

}  // namespace blc::frontend
