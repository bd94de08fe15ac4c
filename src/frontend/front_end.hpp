// The front end's sequence: check the text, compose the unit, read the entry's signature,
// generate its compute wrapper, and compile everything to glslang's SPIR-V module.
#pragma once

#include "blc/compiler.hpp"
#include "frontend/source_index.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace blc::frontend {

struct FrontEndOutput {
    std::vector<std::uint32_t> spirv;  // glslang's module, not yet normalized
    EntrySignature entry;
    std::vector<std::string> dependencies;  // the shader and every file it includes
};

// `sources` receives the shader's text and every file it includes (for SourceIndex::locating).
Status compileGlsl(const std::string& text, const std::string& name, const CompileOptions& options,
                   SourceIndex* sources, FrontEndOutput* out, const DiagnosticConsumer& sink);

}  // namespace blc::frontend
