#include "analysis/integer_cells.hpp"

#include <spirv/unified1/GLSL.std.450.h>

namespace blc::analysis {
namespace {

using ir::Id;
using spv::Op;

// The number of components of a float scalar or vector type; 0 for any other.
unsigned floatComponents(const ir::Module& module, Id type) {
    for (const ir::Instruction& t : module.section(ir::Section::Global)) {
        if (t.result != type) continue;
        if (t.opcode == Op::OpTypeFloat) return 1;
        if (t.opcode == Op::OpTypeVector)
            return floatComponents(module, t.operandWord(0)) == 1 ? t.operandWord(1) : 0;
        return 0;
    }
    return 0;
}

bool isCell(const ir::Module& module, const ir::Instruction& inst,
            const std::unordered_set<Id>& integral) {
    if (inst.opcode != Op::OpExtInst || inst.operands.size() != 3) return false;
    const std::uint32_t op = inst.operandWord(1);
    const bool rounds = op == GLSLstd450Floor || op == GLSLstd450Ceil || op == GLSLstd450Round ||
                        op == GLSLstd450RoundEven;
    // Up to 2 components: the law of a cell is enumerated over 3 integers per component.
    const unsigned n = floatComponents(module, inst.type);
    return rounds && n >= 1 && n <= 2 && integral.count(inst.operandWord(2)) == 0;
}

// Instructions whose copies at each integer compute the same as the original: no memory, no
// calls, no control flow.
bool copyable(Op op) {
    switch (op) {
        case Op::OpLoad:
        case Op::OpStore:
        case Op::OpAccessChain:
        case Op::OpInBoundsAccessChain:
        case Op::OpVariable:
        case Op::OpFunctionCall:
        case Op::OpPhi:
        case Op::OpCopyMemory: return false;
        default: return true;
    }
}

// Conversions and components of the cell carry its moments as they are, exact already.
bool carriesCell(const std::unordered_map<Id, const ir::Instruction*>& definitions, Id value,
                 Id cell) {
    if (value == cell) return true;
    const auto def = definitions.find(value);
    if (def == definitions.end()) return false;
    const Op op = def->second->opcode;
    const bool passes = op == Op::OpConvertFToS || op == Op::OpConvertFToU ||
                        op == Op::OpCompositeExtract || op == Op::OpCopyObject;
    return passes && carriesCell(definitions, def->second->operandWord(0), cell);
}

}  // namespace

IntegerCells integerCells(const ir::Module& module, const ir::Function& function,
                          const std::unordered_set<Id>& varying,
                          const std::unordered_set<Id>& integral) {
    IntegerCells cells;
    std::unordered_map<Id, const ir::Instruction*> definitions;
    for (const ir::Block& block : function.blocks)
        for (const ir::Instruction& inst : block.body) {
            definitions[inst.result] = &inst;
            if (inst.result == 0 || varying.count(inst.result) == 0) continue;
            if (isCell(module, inst, integral)) {
                cells.cellOf[inst.result] = inst.result;
                continue;
            }
            if (!copyable(inst.opcode)) continue;
            Id cell = 0;
            bool one = true;
            inst.forEachIdOperand([&](const Id& operand) {
                if (varying.count(operand) == 0) return;
                const auto c = cells.cellOf.find(operand);
                if (c == cells.cellOf.end() || (cell != 0 && cell != c->second)) {
                    one = false;
                    return;
                }
                cell = c->second;
            });
            if (one && cell != 0) cells.cellOf[inst.result] = cell;
        }
    for (const ir::Block& block : function.blocks)
        for (const ir::Instruction& inst : block.body) {
            const auto own = cells.cellOf.find(inst.result);
            inst.forEachIdOperand([&](const Id& operand) {
                const auto c = cells.cellOf.find(operand);
                if (c == cells.cellOf.end() || c->second == operand) return;
                if ((own == cells.cellOf.end() || own->second != c->second) &&
                    !carriesCell(definitions, operand, c->second))
                    cells.frontier.insert(operand);
            });
        }
    return cells;
}

}  // namespace blc::analysis
