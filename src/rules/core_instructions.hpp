// One record per SPIR-V core instruction that normalization can leave in the entry
// (docs/architecture.md, "Adding an instruction"): blc's rule for it, or why no set smooths it.
// What the analyses know of these depends on which operand varies (a product by a constant is
// affine, by a varying value smooth), so that stays with them.
#pragma once

#include "rules/rule_table.hpp"

#include <spirv/unified1/spirv.hpp11>

#include <map>
#include <optional>

namespace blc::rules {

struct CoreInstruction {
    std::optional<Rule> blc;                  // blc's rule, or
    const char* deterministicOnly = nullptr;  // why there is none: its operands must not vary
};

const std::map<spv::Op, CoreInstruction>& coreInstructions();

// The record of `op`; nullptr for an instruction without one (loads, stores, control flow).
const CoreInstruction* coreInstruction(spv::Op op);

}  // namespace blc::rules
