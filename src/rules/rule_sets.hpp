// The tables of the rule sets. Each set other than blc is written as its differences from the
// blc table, so that what a set changes is listed in one place.
#pragma once

#include "rules/rule_table.hpp"

#include <spirv/unified1/spirv.hpp11>

#include <cstdint>
#include <map>

namespace blc::rules {

struct RuleTables {
    std::map<spv::Op, Rule> core;
    std::map<std::uint32_t, Rule> glsl;  // GLSL.std.450 instructions

    const Rule* find(const ir::Instruction& inst) const;
};

const RuleTables& blcRules();
const RuleTables& yb18Rules();
const RuleTables& dornRules();
const RuleTables& li20Rules(RuleSet::Clamped rule);
const RuleTables& monteCarloRules();

}  // namespace blc::rules
