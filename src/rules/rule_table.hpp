// The rule table: for every instruction that normalization can leave varying, the rule that
// gives the mean and variance of its result from its operands' (rules.md). Keyed by opcode, and
// by GLSL.std.450 instruction for OpExtInst. Instructions that only ever compute on deterministic
// values (integer arithmetic, conversions, ...) have no rule: a varying one is reported.
#pragma once

#include "codegen/emitter.hpp"
#include "ir/module.hpp"

#include <optional>
#include <string>
#include <vector>

namespace blc::rules {

using codegen::Emitter;
using codegen::Moments;

// Emits the rule's code. `inst` is the original instruction with its operands already replaced
// by their means; `operands` holds the moments of its id operands in order (for OpExtInst, of
// the instruction's arguments). Returns nothing when the rule does not apply to these operands
// (a varying divisor of mod, say); `why` then says what.
using Handler = std::optional<Moments> (*)(Emitter& e, const ir::Instruction& inst,
                                           const std::vector<Moments>& operands, std::string* why);

struct Rule {
    const char* name;
    bool exact;     // exact for Gaussian (or independent Gaussian) operands, up to float rounding
    unsigned cost;  // rough instructions emitted per component, beyond the original
    Handler emit;
};

// The rule for `inst`, or nullptr when there is none.
const Rule* findRule(const ir::Instruction& inst);

}  // namespace blc::rules
