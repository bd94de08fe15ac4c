// Composes the one translation unit glslang sees: the user's shader and a generated compute
// wrapper, joined with #line directives so that every diagnostic and every
// OpLine still names the file and line it came from. (One string, because glslang 12 crashes
// on debug info from several strings.) The runtime atomics are compiled on their own and
// linked into the band-limited module (rules/runtime_library.hpp).
#pragma once

#include "blc/compiler.hpp"

#include <string>

namespace blc::frontend {

struct ComposedSource {
    std::string text;
    unsigned glslVersion = 450;
};

// The user's `#version` line decides the version (450 when absent); it is blanked in place so
// line numbers do not move. Returns false after reporting a version blc cannot compile.
bool composeSource(const std::string& userText, const std::string& userName,
                   const std::vector<Define>& defines, ComposedSource* out,
                   const DiagnosticConsumer& sink);

// The composed unit followed by the wrapper main().
std::string withWrapper(const ComposedSource& composed, const std::string& wrapper);

// The compute shader main() of `kernel` (see Kernel): it feeds the entry function from binding 0
// and stores the results in binding 1, one input point per invocation; with `singlePoint`, every
// invocation the first point (the form that exporting the entry as a function starts from).
std::string computeWrapper(const EntrySignature& entry, Kernel kernel, bool singlePoint);

// The file name under which the wrapper appears in diagnostics and line info.
inline constexpr const char* kWrapperName = "<blc wrapper>";

}  // namespace blc::frontend
