// The exported function (export_function.hpp) as GLSL source, to include in a shader of any
// stage, and a fragment shader around it (docs/renderer.md).
#pragma once

#include "blc/compiler.hpp"
#include "ir/module.hpp"

#include <string>
#include <vector>

namespace blc::codegen {

// The GLSL 450 text of the function that `exported` exports: the function alone, its
// parameters named after the entry's (each smoothed one followed by NAME_variance, the out
// variance last), every name it declares at file scope prefixed with the function's name.
Status glslFunction(const ir::Module& exported, const CompileOptions& options,
                    const EntrySignature& entry, std::string* text, const DiagnosticConsumer& sink);

// The GLSL function's parameter names: each entry parameter's, each smoothed one followed by
// NAME_variance where `bandlimited`, then "variance" for the out variance where asked.
std::vector<std::string> glslParameters(const EntrySignature& entry, bool bandlimited,
                                        bool outputVariance);

// A fragment shader that computes the function for interpolated inputs, one per parameter at
// locations 0, 1, ..., with each smoothed parameter's variance from its pixel footprint, and
// writes the result to location 0 as a vec4. `function` is glslFunction's text.
std::string fragmentShader(const std::string& function, const EntrySignature& entry,
                           bool bandlimited);

}  // namespace blc::codegen
