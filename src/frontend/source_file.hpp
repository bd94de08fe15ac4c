// Reading a shader source file, refusing what is not GLSL text.
#pragma once

#include "blc/diagnostic.hpp"

#include <optional>
#include <string>

namespace blc::frontend {

// The file's bytes, or nothing after reporting why it cannot be read.
std::optional<std::string> readSourceFile(const std::string& path, const DiagnosticConsumer& sink);

// Reports (at its line) a NUL byte or other control byte that no GLSL text contains.
bool checkIsText(const std::string& text, const std::string& name, const DiagnosticConsumer& sink);

}  // namespace blc::frontend
