// The rule table is complete: every instruction that normalization can leave in the entry
// function (the arithmetic, conversion, composite, relational, logical and bit opcodes, and
// every GLSL.std.450 instruction) has a blc rule or is marked deterministic only.
#include "rules/rule_table.hpp"

#include <spirv/unified1/GLSL.std.450.h>
#include <catch2/catch.hpp>
#include <spirv-tools/libspirv.hpp>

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
