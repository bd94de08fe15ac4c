// Integers computed from varying values: float twins of integer instructions, and the rules of
// the integer instructions that have no float twin (comparisons, equality, conversions).
#pragma once

#include "rules/rule_table.hpp"

namespace blc::rules {

// The integer of `type` (signed or not) nearest a float mean: where a value held in a float
// meets an instruction that takes the integer (at zero variance, the integer itself).
ir::Id nearestInteger(Emitter& e, ir::Id mean, ir::Id type);

// `inst`, operands at their means, on floats where it or an operand is of an integer type: the
// result type made float and the means of deterministic integer operands converted (in `inst`
// and `operands`). Other instructions are left as they are.
void toFloatTwin(Emitter& e, ir::Instruction& inst, std::vector<Moments>& operands);

// Integer +, -, *, negation and mod by the set's rule for the float instruction (fadd, ...);
// mod at zero variance the integer mod itself (GLSL leaves % of negative values open).
std::optional<Moments> integerArithmetic(Emitter& e, const ir::Instruction& inst,
                                         const std::vector<Moments>& operands,
                                         RuleContext& context);

// Integer <, <=, >, >= (signed or not) as float comparisons moved half an integer.
std::optional<Moments> integerComparison(Emitter& e, const ir::Instruction& inst,
                                         const std::vector<Moments>& operands,
                                         RuleContext& context);
// Integer == and !=: the probability of a difference of 0.
std::optional<Moments> integerEquality(Emitter& e, const ir::Instruction& inst,
                                       const std::vector<Moments>& operands, RuleContext& context);
// int(x) and uint(x) of an integer-valued x: x's moments.
std::optional<Moments> toInteger(Emitter& e, const ir::Instruction& inst,
                                 const std::vector<Moments>& operands, RuleContext& context);
// float(i): i's moments, already held in floats.
std::optional<Moments> toFloat(Emitter& e, const ir::Instruction& inst,
                               const std::vector<Moments>& operands, RuleContext& context);

}  // namespace blc::rules
