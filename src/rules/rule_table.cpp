// Finding the rule of a rule set for an instruction.
#include "rules/rule_sets.hpp"

namespace blc::rules {

const Rule* RuleTables::find(const ir::Instruction& inst) const {
    if (inst.opcode == spv::Op::OpExtInst) {
        const auto r = glsl.find(inst.operandWord(1));
        return r == glsl.end() ? nullptr : &r->second;
    }
    const auto r = core.find(inst.opcode);
    return r == core.end() ? nullptr : &r->second;
}

const Rule* findRule(const RuleSet& set, const ir::Instruction& inst) {
    switch (set.kind) {
        case RuleSet::Kind::Blc: return blcRules().find(inst);
        case RuleSet::Kind::Dorn: return dornRules().find(inst);
        case RuleSet::Kind::Yb18: return yb18Rules().find(inst);
        case RuleSet::Kind::MonteCarlo: return monteCarloRules().find(inst);
    }
    return nullptr;
}

}  // namespace blc::rules
