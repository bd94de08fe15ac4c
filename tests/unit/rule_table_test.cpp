// The rule table is complete: every instruction that normalization can leave in the entry
// function (the arithmetic, conversion, composite, relational, logical and bit opcodes, and
// every GLSL.std.450 instruction) has a blc rule or is marked deterministic only.
#include "rules/rule_table.hpp"
#include "ir/glsl_std_450_names.hpp"
#include "rules/rule_sets.hpp"

#include <spirv/unified1/GLSL.std.450.h>
#include <catch2/catch.hpp>
#include <spirv-tools/libspirv.hpp>

#include <functional>
#include <set>
#include <string>

using namespace blc;

TEST_CASE("every instruction has a blc rule or a deterministic-only mark", "[rules]") {
    // Composite 77-84, conversion 109-124, arithmetic 126-152, relational and logical
    // 154-191, bit 194-205, by their numbers in the SPIR-V grammar.
    const std::pair<unsigned, unsigned> ranges[] = {
        {77, 84}, {109, 124}, {126, 152}, {154, 191}, {194, 205}};
    for (const auto& [first, last] : ranges)
        for (unsigned op = first; op <= last; ++op) {
            const std::string name = spvOpcodeString(op);
            if (name == "unknown") continue;  // a gap in the numbering
            INFO("Op" << name);
            ir::Instruction inst;
            inst.opcode = static_cast<spv::Op>(op);
            const bool hasRule = rules::findRule(RuleSet{}, inst) != nullptr;
            CHECK((hasRule || rules::deterministicOnly(inst) != nullptr));
            CHECK_FALSE((hasRule && rules::deterministicOnly(inst) != nullptr));  // not both
        }
    for (std::uint32_t i = 1; i < GLSLstd450Count; ++i) {
        INFO("GLSL.std.450 " << i);
        ir::Instruction inst;
        inst.opcode = spv::Op::OpExtInst;
        inst.operands = {ir::id(1), ir::literal(i)};
        const bool hasRule = rules::findRule(RuleSet{}, inst) != nullptr;
        CHECK((hasRule || rules::deterministicOnly(inst) != nullptr));
        CHECK_FALSE((hasRule && rules::deterministicOnly(inst) != nullptr));  // not both
    }
}

namespace {

// The instructions of blc's rows, by name, for which `keep` holds of `set`'s rule (nullptr
// where it has none) and blc's.
std::set<std::string> blcRowsWhere(
    const char* set, const std::function<bool(const rules::Rule*, const rules::Rule&)>& keep) {
    const RuleSet derived = *ruleSetFromName(set);
    std::set<std::string> names;
    for (const auto& [op, rule] : rules::blcRules().core) {
        ir::Instruction inst;
        inst.opcode = op;
        if (keep(rules::findRule(derived, inst), rule))
            names.insert(std::string("Op") + spvOpcodeString(static_cast<unsigned>(op)));
    }
    for (const auto& [number, rule] : rules::blcRules().glsl) {
        ir::Instruction inst;
        inst.opcode = spv::Op::OpExtInst;
        inst.operands = {ir::id(1), ir::literal(number)};
        if (keep(rules::findRule(derived, inst), rule)) names.insert(ir::glslStd450Name(number));
    }
    return names;
}

// The instructions for which `set` has blc's own rule (the same description, cost and
// exactness).
std::set<std::string> sharedWithBlc(const char* set) {
    return blcRowsWhere(set, [](const rules::Rule* own, const rules::Rule& blc) {
        return own != nullptr && std::string(own->name) == blc.name && own->cost == blc.cost &&
               own->exact == blc.exact;
    });
}

// The instructions blc has a rule for and `set` has none for.
std::set<std::string> withoutRule(const char* set) {
    return blcRowsWhere(set,
                        [](const rules::Rule* own, const rules::Rule&) { return own == nullptr; });
}

std::string joined(const std::set<std::string>& names) {
    std::string all;
    for (const std::string& n : names) all += n + " ";
    return all;
}

}  // namespace

TEST_CASE("dorn and yb18 take blc's rules only where they say so", "[rules]") {
    // Rows that move components, negate, combine probabilities, or take integers as floats are
    // blc's in every set.
    const std::string structural =
        "OpCompositeConstruct OpCompositeExtract OpCompositeInsert OpConvertFToS "
        "OpConvertFToU OpConvertSToF OpConvertUToF OpCopyObject OpFNegate OpFOrdEqual "
        "OpFOrdNotEqual OpFUnordEqual OpFUnordNotEqual OpIAdd OpIEqual OpIMul OpINotEqual "
        "OpISub OpLogicalAnd OpLogicalEqual OpLogicalNot OpLogicalNotEqual OpLogicalOr "
        "OpSGreaterThan OpSGreaterThanEqual OpSLessThan OpSLessThanEqual OpSMod OpSNegate "
        "OpUGreaterThan OpUGreaterThanEqual OpULessThan OpULessThanEqual OpUMod "
        "OpVectorShuffle ";
    // Dorn's s(c a) = |c| sa is blc's scaling; everything else is Dorn's own.
    CHECK(joined(sharedWithBlc("dorn")) == "Degrees " + structural + "Radians ");
    // Yang & Barnes' closed forms that coincide with blc's (docs/rules.md §2).
    CHECK(joined(sharedWithBlc("yb18")) ==
          "Cos Degrees Exp2 FAbs FMax FMin FMix FSign Fma InverseSqrt Length NMax NMin "
          "Normalize OpCompositeConstruct OpCompositeExtract OpCompositeInsert OpConvertFToS "
          "OpConvertFToU OpConvertSToF OpConvertUToF OpCopyObject OpDot OpFAdd OpFDiv OpFMul "
          "OpFNegate OpFOrdEqual OpFOrdGreaterThan OpFOrdGreaterThanEqual OpFOrdLessThan "
          "OpFOrdLessThanEqual OpFOrdNotEqual OpFSub OpFUnordEqual OpFUnordGreaterThan "
          "OpFUnordGreaterThanEqual OpFUnordLessThan OpFUnordLessThanEqual OpFUnordNotEqual "
          "OpIAdd OpIEqual OpIMul OpINotEqual OpISub OpLogicalAnd OpLogicalEqual "
          "OpLogicalNot OpLogicalNotEqual OpLogicalOr OpMatrixTimesVector OpSGreaterThan "
          "OpSGreaterThanEqual OpSLessThan OpSLessThanEqual OpSMod OpSNegate OpUGreaterThan "
          "OpUGreaterThanEqual OpULessThan OpULessThanEqual OpUMod OpVectorShuffle "
          "OpVectorTimesMatrix OpVectorTimesScalar Radians Sqrt Step ");
    // Each of dorn's functions of one argument has a rule of its own.
    for (const std::uint32_t f :
         {GLSLstd450Exp2, GLSLstd450Log2, GLSLstd450Atan, GLSLstd450Ceil, GLSLstd450Round,
          GLSLstd450NMin, GLSLstd450NMax, GLSLstd450NClamp}) {
        INFO(ir::glslStd450Name(f));
        ir::Instruction inst;
        inst.opcode = spv::Op::OpExtInst;
        inst.operands = {ir::id(1), ir::literal(f)};
        CHECK(rules::findRule(*ruleSetFromName("dorn"), inst) != nullptr);
    }
}

TEST_CASE("the sets from the literature decide every instruction that blc smooths", "[rules]") {
    // A row added to blc's table joins neither dorn nor yb18 unseen (the test above), and is
    // not left out of them unseen either: each set has its own rule, blc's, or none, and the
    // nones are these (docs/rules.md §2, §3): neither paper treats the geometric functions, and
    // Yang & Barnes have no rule for log or atan2, nor for the roundings besides floor.
    CHECK(joined(withoutRule("dorn")) == "Cross Distance FaceForward Reflect Refract ");
    CHECK(joined(withoutRule("yb18")) ==
          "Atan Atan2 Ceil Cross Distance FaceForward Log Log2 Reflect Refract Round RoundEven ");
}
