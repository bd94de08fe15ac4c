// Emits the instructions of a band-limited function: typed arithmetic in which a null id means
// an exact zero (so deterministic operands cost nothing), constants, and calls into the runtime
// library with glslang's calling convention (arguments through Function variables).
#pragma once

#include "ir/builder.hpp"
#include "rules/runtime_library.hpp"

#include <spirv/unified1/GLSL.std.450.h>

#include <map>
#include <string>
#include <vector>

namespace blc::rules {

// The mean and variance of a value. var == 0 means exactly zero: the value is deterministic.
// `linear` holds, where correlations are tracked, the value's coefficients g on the k
// independent standard normals of the smoothed inputs, each of the value's type (0: exactly
// zero): the value is mean + g . z + e, with e independent of everything else and
// Var(e) = var - |g|^2 (docs/correlation.md). Empty: no linear part is known, and the value is
// taken as independent of every other.
struct Moments {
    ir::Id mean = 0;
    ir::Id var = 0;
    std::vector<ir::Id> linear = {};
    bool varying() const { return var != 0; }
};

class Emitter {
public:
    Emitter(ir::Module& module, RuntimeLinker& runtime);

    ir::Builder& builder() { return builder_; }
    ir::Module& module() { return module_; }
    // Gives an original instruction's decorations (NoContraction under --exact) to a copy.
    ir::DecorationCopier& decorations() { return decorations_; }
    std::vector<ir::Instruction>& body() { return body_; }
    std::vector<ir::Instruction>& variables() { return variables_; }
    // The body's instructions as they will be once the runtime's calls are inlined.
    std::size_t inlinedSize() const { return body_.size() - passing_ + calledInstructions_; }
    void setLocation(const ir::SourceLoc& loc) { loc_ = loc; }

    // Types.
    ir::Id typeOf(ir::Id value) const;
    ir::Id floatType();
    ir::Id floatVector(unsigned components);  // float for 1
    unsigned components(ir::Id type) const;   // of a scalar or vector type
    ir::Id componentType(ir::Id type) const;
    bool isBoolType(ir::Id type) const;
    // Of integers (signed or not), and of signed integers.
    bool isIntType(ir::Id type) const;
    bool isSignedIntType(ir::Id type) const;
    // The float type with as many components as `type` (bool vectors become probabilities).
    ir::Id asFloat(ir::Id type);
    // The bool type with as many components as `type` (for comparisons of its values).
    ir::Id asBool(ir::Id type);

    // Instructions, appended to the body with the current source location.
    ir::Id op(spv::Op opcode, ir::Id type, const std::vector<ir::Word>& operands);
    ir::Id op(spv::Op opcode, ir::Id type, std::initializer_list<ir::Id> operands);
    ir::Id ext(GLSLstd450 instruction, ir::Id type, std::initializer_list<ir::Id> operands);
    void keep(const ir::Instruction& inst);  // the original instruction, as it is
    // The instruction that defines `value` if it is among the last few emitted; nullptr if not.
    const ir::Instruction* recent(ir::Id value) const;

    // Constants: a float splatted to `type`, and a bool.
    ir::Id constant(ir::Id type, float value);
    ir::Id constantBool(bool value) { return builder_.constantBool(value); }

    // Arithmetic on values of one float type; 0 stands for an exact zero.
    ir::Id add(ir::Id a, ir::Id b);
    ir::Id sub(ir::Id a, ir::Id b);
    ir::Id mul(ir::Id a, ir::Id b);
    ir::Id square(ir::Id a) { return mul(a, a); }
    ir::Id scale(ir::Id a, float c);
    // A zero of `type` where `value` is 0 (for operands that need a real id).
    ir::Id materialize(ir::Id value, ir::Id type);

    ir::Id extract(ir::Id composite, unsigned index);
    ir::Id construct(ir::Id type, const std::vector<ir::Id>& parts);

    // Calls the runtime function `name` with scalar arguments.
    ir::Id call(const std::string& name, ir::Id resultType, const std::vector<ir::Id>& args);

    // Calls the scalar runtime function `name` (returning vec2(mean, variance)) once per
    // component: `args` are per-component values (or scalars, passed to every call), of float
    // or bool type. Returns the moments with `resultType`.
    Moments callPerComponent(const std::string& name, ir::Id resultType,
                             const std::vector<ir::Id>& args);
    // The same for a runtime function returning one float: the results as `resultType`.
    ir::Id callEach(const std::string& name, ir::Id resultType, const std::vector<ir::Id>& args);
    // The same for one returning vec`parts`: each part's results as `resultType`.
    std::vector<ir::Id> callParts(const std::string& name, ir::Id resultType,
                                  const std::vector<ir::Id>& args, unsigned parts);
    bool hasFunction(const std::string& name) { return runtime_.function(name) != 0; }

private:
    ir::Id callScalar(ir::Id function, ir::Id resultType, const std::vector<ir::Id>& args);

    ir::Module& module_;
    ir::Builder builder_;
    ir::DecorationCopier decorations_;
    RuntimeLinker& runtime_;
    std::map<ir::Id, ir::Id> types_;
    std::vector<ir::Instruction> body_;
    std::vector<ir::Instruction> variables_;  // Function variables, placed first in the block
    ir::SourceLoc loc_;
    ir::Id glsl_ = 0;
    std::size_t calledInstructions_ = 0;  // the called functions' bodies, once per call
    std::size_t passing_ = 0;             // the calls and their arguments' stores
};

}  // namespace blc::rules
