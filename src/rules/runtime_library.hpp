// The runtime atomics (runtime/bandlimit_atomics.glsl) as a library of SPIR-V functions:
// compiled when blc is built (rules/runtime_spirv.hpp), and linked function by function into a
// band-limited module, with their types and constants merged into the module's own.
#pragma once

#include "blc/diagnostic.hpp"
#include "ir/module.hpp"

#include <map>
#include <string>

namespace blc::rules {

// The compiled runtime, or nullptr after a diagnostic (an error in the runtime is a bug of blc).
const ir::Module* runtimeLibrary(const DiagnosticConsumer& sink);

class RuntimeLinker {
public:
    RuntimeLinker(ir::Module& target, const ir::Module& library);

    // The id in the target of the runtime function `name` (its GLSL name, e.g.
    // "blc_sin_moments"), linked with everything it calls on first use; 0 if there is none.
    ir::Id function(const std::string& name);
    // The instructions that inlining a call of the linked function `linked` adds (its body but
    // the return and the loads of its parameters, codegen/inline_calls.hpp).
    std::size_t instructions(ir::Id linked) const { return sizes_.at(linked); }

private:
    ir::Id global(ir::Id libraryId);
    ir::Id link(const ir::Function& function);

    ir::Module& target_;
    const ir::Module& library_;
    std::map<std::string, const ir::Function*> byName_;
    std::map<ir::Id, const ir::Function*> byId_;
    std::map<ir::Id, std::string> names_;  // library function id -> its unmangled name
    std::map<ir::Id, ir::Id> globals_;     // library id -> target id
    std::map<ir::Id, ir::Id> functions_;   // library function id -> target function id
    std::map<ir::Id, std::size_t> sizes_;  // target function id -> its instructions
};

}  // namespace blc::rules
