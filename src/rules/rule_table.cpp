// Finding the rule of a rule set for an instruction.
#include "rules/glsl_functions.hpp"
#include "rules/rule_sets.hpp"

#include <map>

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
    using spv::Op;
    static const char* const kInteger = "integer and bit operations, conversions";
    static const char* const kBits =
        "bit operations (on floats, write mod(x, 2.0) for x & 1, floor(x / 2.0) for x >> 1, "
        "x * 2.0 for x << 1)";
    static const char* const kDivision =
        "integer division (on floats, write floor(x / y) where x / y >= 0, ceil(x / y) where it is "
        "negative)";
    static const char* const kMatrix = "products of matrices";
    static const char* const kClassify = "classifying a float (NaN, infinity)";
    static const std::map<Op, const char*> core = {
        {Op::OpUConvert, kInteger},
        {Op::OpSConvert, kInteger},
        {Op::OpFConvert, kInteger},
        {Op::OpQuantizeToF16, kInteger},
        {Op::OpBitcast, kInteger},
        {Op::OpUDiv, kDivision},
        {Op::OpSDiv, kDivision},
        {Op::OpSRem, "the remainder of a truncated integer quotient (write mod(x, y) on floats)"},
        {Op::OpShiftRightLogical, kBits},
        {Op::OpShiftRightArithmetic, kBits},
        {Op::OpShiftLeftLogical, kBits},
        {Op::OpBitwiseOr, kBits},
        {Op::OpBitwiseXor, kBits},
        {Op::OpBitwiseAnd, kBits},
        {Op::OpNot, kBits},
        {Op::OpBitFieldInsert, kBits},
        {Op::OpBitFieldSExtract, kBits},
        {Op::OpBitFieldUExtract, kBits},
        {Op::OpBitReverse, kBits},
        {Op::OpBitCount, kBits},
        {Op::OpFRem, "the remainder of a truncated quotient (write mod() for a periodic value)"},
        {Op::OpTranspose, kMatrix},
        {Op::OpMatrixTimesScalar, kMatrix},
        {Op::OpMatrixTimesMatrix, kMatrix},
        {Op::OpOuterProduct, kMatrix},
        {Op::OpIsFinite, kClassify},
        {Op::OpIsNormal, kClassify},
        {Op::OpSignBitSet, kClassify},
        {Op::OpLessOrGreater, kClassify},
        {Op::OpOrdered, kClassify},
        {Op::OpUnordered, kClassify},
        {Op::OpVectorExtractDynamic, "indexing with a computed index"},
        {Op::OpVectorInsertDynamic, "indexing with a computed index"},
        {Op::OpConvertPtrToU, kInteger},
        {Op::OpConvertUToPtr, kInteger},
        {Op::OpSatConvertSToU, kInteger},
        {Op::OpSatConvertUToS, kInteger},
        {Op::OpPtrCastToGeneric, kInteger},
        {Op::OpGenericCastToPtr, kInteger},
        {Op::OpGenericCastToPtrExplicit, kInteger},
        {Op::OpIAddCarry, kInteger},
        {Op::OpISubBorrow, kInteger},
        {Op::OpUMulExtended, kInteger},
        {Op::OpSMulExtended, kInteger},
        {Op::OpIsNan, kClassify},
        {Op::OpIsInf, kClassify},
        {Op::OpAny, "reducing a bool vector"},
        {Op::OpAll, "reducing a bool vector"},
    };
    if (inst.opcode == Op::OpExtInst) {
        const GlslFunction* record = glslFunction(inst);
        return record == nullptr ? nullptr : record->deterministicOnly;
    }
    const auto c = core.find(inst.opcode);
    return c == core.end() ? nullptr : c->second;
}

}  // namespace blc::rules
