// The text of runtime/bandlimit_atomics.glsl, embedded at build time.
#pragma once

#include <string_view>

namespace blc::frontend {

inline constexpr std::string_view kRuntimeFileName = "runtime/bandlimit_atomics.glsl";
std::string_view runtimeSource();

}  // namespace blc::frontend
