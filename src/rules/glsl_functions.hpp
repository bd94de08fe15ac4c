// One record per GLSL.std.450 instruction (docs/architecture.md, "Adding an instruction"): blc's
// rule for it, or why no set smooths it; for a function smooth in its first argument, its
// derivatives there, from which the first-order set (blc:linear) and the Taylor rule
// (li20:taylor) take it; and what the analyses know of it (its range, domain, period, whether
// it is integral, affine or smooth), which the transform hands down to them. The sets from the
// literature decide in their own tables which of blc's rows they share (rule_sets.hpp).
#pragma once

#include "analysis/function_facts.hpp"
#include "rules/rule_table.hpp"

#include <cstdint>
#include <map>
#include <optional>

namespace blc::rules {

// f'(u) and f''(u) from u, y = f(u) and, for pow, its exponent q (0 for the others); `second`
// is given f'(u) as `first`. Of `type`, a float or a float vector.
struct Derivatives {
    ir::Id (*first)(Emitter& e, ir::Id type, ir::Id u, ir::Id y, ir::Id q) = nullptr;
    ir::Id (*second)(Emitter& e, ir::Id type, ir::Id u, ir::Id y, ir::Id q, ir::Id first) = nullptr;
    explicit operator bool() const { return first != nullptr; }
};

struct GlslFunction {
    std::optional<Rule> blc;                  // blc's rule, or
    const char* deterministicOnly = nullptr;  // why there is none: its operands must not vary
    Derivatives derivatives;                  // where smooth in its first argument
    analysis::FunctionFacts facts;            // what the analyses know of it
};

// Every GLSL.std.450 instruction's record, by its number.
const std::map<std::uint32_t, GlslFunction>& glslFunctions();

// The record of an OpExtInst of GLSL.std.450; nullptr for a number the grammar does not define.
const GlslFunction* glslFunction(const ir::Instruction& inst);

// The facts of the record of GLSL.std.450 instruction `function`, for the analyses
// (analysis::FunctionFactsOf); nullptr for a number without a record.
const analysis::FunctionFacts* glslFacts(std::uint32_t function);

}  // namespace blc::rules
