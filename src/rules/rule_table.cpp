// Finding the rule of a rule set for an instruction.
#include "rules/core_instructions.hpp"
#include "rules/glsl_functions.hpp"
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

RuleTables blcRows(std::initializer_list<spv::Op> core, std::initializer_list<std::uint32_t> glsl) {
    using spv::Op;
    RuleTables t;
    for (const Op op :
         {Op::OpFNegate, Op::OpCompositeConstruct, Op::OpCompositeExtract, Op::OpCompositeInsert,
          Op::OpVectorShuffle, Op::OpCopyObject, Op::OpLogicalAnd, Op::OpLogicalOr,
          Op::OpLogicalNot, Op::OpLogicalEqual, Op::OpLogicalNotEqual, Op::OpFOrdEqual,
          Op::OpFUnordEqual, Op::OpFOrdNotEqual, Op::OpFUnordNotEqual,
          // integers as floats: each through the set's own float rule
          Op::OpIAdd, Op::OpISub, Op::OpIMul, Op::OpSNegate, Op::OpSMod, Op::OpUMod,
          Op::OpSLessThan, Op::OpSLessThanEqual, Op::OpSGreaterThan, Op::OpSGreaterThanEqual,
          Op::OpULessThan, Op::OpULessThanEqual, Op::OpUGreaterThan, Op::OpUGreaterThanEqual,
          Op::OpIEqual, Op::OpINotEqual, Op::OpConvertFToS, Op::OpConvertFToU, Op::OpConvertSToF,
          Op::OpConvertUToF})
        t.core.emplace(op, blcRules().core.at(op));
    for (const spv::Op op : core) t.core.emplace(op, blcRules().core.at(op));
    for (const std::uint32_t f : glsl) t.glsl.emplace(f, blcRules().glsl.at(f));
    return t;
}

namespace {

// The "mean" set's one rule: the instruction on its operands' means (as `inst` already is), its
// result taken as deterministic, so nothing after it pays for its variance.
std::optional<Moments> atTheMean(Emitter& e, const ir::Instruction& inst,
                                 const std::vector<Moments>&, RuleContext&) {
    e.keep(inst);
    return Moments{inst.result, 0};
}

const Rule kAtTheMean{"at the mean", false, 0, atTheMean};

}  // namespace

const Rule* findRule(const RuleSet& set, const ir::Instruction& inst) {
    switch (set.kind) {
        case RuleSet::Kind::Blc:
            return set.firstOrder ? firstOrderRules().find(inst) : blcRules().find(inst);
        case RuleSet::Kind::Dorn: return dornRules().find(inst);
        case RuleSet::Kind::Yb18: return yb18Rules().find(inst);
        case RuleSet::Kind::Li20: return li20Rules(set.clamped).find(inst);
        case RuleSet::Kind::MonteCarlo: return monteCarloRules().find(inst);
        case RuleSet::Kind::Quadrature: return directionalQuadratureRules().find(inst);
        case RuleSet::Kind::Mean: return &kAtTheMean;
    }
    return nullptr;
}

const char* deterministicOnly(const ir::Instruction& inst) {
    if (inst.opcode == spv::Op::OpExtInst) {
        const GlslFunction* record = glslFunction(inst);
        return record == nullptr ? nullptr : record->deterministicOnly;
    }
    const CoreInstruction* record = coreInstruction(inst.opcode);
    return record == nullptr ? nullptr : record->deterministicOnly;
}

}  // namespace blc::rules
