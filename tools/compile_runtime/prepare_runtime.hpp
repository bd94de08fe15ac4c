// Readies the compiled runtime for inlining by blc's own inliner (codegen/inline_calls.hpp):
// every function made free of calls, with one return, its locals promoted to SSA values and its
// parameters only ever loaded. docs/architecture.md, "The runtime library".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace blc::runtime {

// Rewrites `words` (glslang's module of the runtime); returns "" or what went wrong.
std::string prepareForInlining(std::vector<std::uint32_t>* words);

}  // namespace blc::runtime
