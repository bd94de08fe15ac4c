// The rule table: for every instruction that normalization can leave varying, the rule of each
// rule set that gives the mean and variance of its result from its operands' (docs/rules.md).
// Keyed by opcode, and by GLSL.std.450 instruction for OpExtInst. Instructions that only ever
// compute on deterministic values (integer arithmetic, conversions, ...) have no rule: a varying
// one is reported.
#pragma once

#include "analysis/ranges.hpp"
#include "blc/compiler.hpp"
#include "ir/module.hpp"
#include "rules/emitter.hpp"

#include <optional>
#include <string>
#include <vector>

namespace blc::rules {

// What the transform knows of the entry's values, for a rule over more than one instruction.
class Values {
public:
    virtual ~Values() = default;
    // The instruction of the original entry that defines `value`; nullptr for a constant, a
    // global, or anything defined outside the entry.
    virtual const ir::Instruction* definition(ir::Id value) const = 0;
    virtual Moments moments(ir::Id value) const = 0;           // of the band-limited code
    virtual analysis::Interval range(ir::Id value) const = 0;  // the hull of its components
    // An atan2 read only through functions of period 2 pi (analysis/periodic_angles.hpp).
    virtual bool readPeriodically(ir::Id angle) const = 0;
    virtual RuleSet setFor(const ir::Instruction& inst) const = 0;
    // k, the smoothed inputs' components: the first k coefficients of a linear part.
    virtual unsigned inputComponents() const = 0;
    // Whether `value` is read by an instruction under another rule set than its own, or is a
    // result of the entry: where the code under one set ends.
    virtual bool leavesItsSet(ir::Id value) const = 0;
};

struct RuleContext {
    unsigned samples = 0;  // of the Monte Carlo rule
    // Per operand (as `operands`), its interval from the range analysis, the hull over its
    // components.
    std::vector<analysis::Interval> ranges;
    std::vector<bool> integral;  // per operand: it only takes integer values
    std::string why;             // set by a rule that does not apply to its operands
    const Values* values = nullptr;
    // The operands carry their linear parts (Moments::linear) and the rule is to give the
    // result's; otherwise every operand's part is empty and the rule takes them as independent.
    bool correlated = false;
};

// Emits the rule's code. `inst` is the original instruction with its operands already replaced
// by their means; `operands` holds the moments of its id operands in order (for OpExtInst, of
// the instruction's arguments). Returns nothing when the rule does not apply to these operands
// (a varying divisor of mod, say); `context.why` then says what.
using Handler = std::optional<Moments> (*)(Emitter& e, const ir::Instruction& inst,
                                           const std::vector<Moments>& operands,
                                           RuleContext& context);

struct Rule {
    const char* name;
    bool exact;     // exact for Gaussian (or independent Gaussian) operands, up to float rounding
    unsigned cost;  // rough instructions emitted per component, beyond the original
    Handler emit;
    // The moments combine the operands' under an assumed joint distribution (Gaussian, or a
    // linear part plus an independent residual), so they may be no distribution's on the
    // result's range: the blc sets bound them by it (withinRange, docs/rules.md).
    bool combinesOperands = false;
};

// The rule of `set` for `inst`, or nullptr when the set has none.
const Rule* findRule(const RuleSet& set, const ir::Instruction& inst);

// For an instruction that no set smooths, why (it is marked "deterministic only": its operands
// must not vary); nullptr for the others. Every instruction that normalization can leave in the
// entry has a blc rule or this mark.
const char* deterministicOnly(const ir::Instruction& inst);

}  // namespace blc::rules
