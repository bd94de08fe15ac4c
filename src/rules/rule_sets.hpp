// The tables of the rule sets. The li20 sets and mc are written as their differences from the
// blc table; dorn and yb18, whose rules are published, name the blc rows they share, so that a
// row added to blc does not join them unseen.
#pragma once

#include "rules/rule_table.hpp"

#include <spirv/unified1/spirv.hpp11>

#include <cstdint>
#include <initializer_list>
#include <map>

namespace blc::rules {

struct RuleTables {
    std::map<spv::Op, Rule> core;
    std::map<std::uint32_t, Rule> glsl;  // GLSL.std.450 instructions

    const Rule* find(const ir::Instruction& inst) const;
};

const RuleTables& blcRules();
// The rows of blc's table for these instructions, and for those that are the same in every set
// (moving components, negation, logic and equality on probabilities).
RuleTables blcRows(std::initializer_list<spv::Op> core, std::initializer_list<std::uint32_t> glsl);
// blc's table with the smooth functions to first order at the mean ("blc:linear").
const RuleTables& firstOrderRules();
const RuleTables& yb18Rules();
const RuleTables& dornRules();
const RuleTables& li20Rules(RuleSet::Clamped rule);
const RuleTables& monteCarloRules();
const RuleTables& directionalQuadratureRules();

}  // namespace blc::rules
