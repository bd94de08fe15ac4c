#include "analysis/integer_cells.hpp"

#include <spirv/unified1/GLSL.std.450.h>

#include <vector>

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

// The GLSL.std.450 instruction `inst` applies to a float or vec2 that is not `integral`
// already, or 0. Up to 2 components: a cell's law is enumerated over 3 integers per component.
std::uint32_t onFractionalValue(const ir::Module& module, const ir::Instruction& inst,
                                const std::unordered_set<Id>& integral) {
    if (inst.opcode != Op::OpExtInst || inst.operands.size() != 3) return 0;
    const unsigned n = floatComponents(module, inst.type);
    if (n < 1 || n > 2 || integral.count(inst.operandWord(2)) != 0) return 0;
    return inst.operandWord(1);
}

bool isCell(const ir::Module& module, const ir::Instruction& inst,
            const std::unordered_set<Id>& integral) {
    const std::uint32_t op = onFractionalValue(module, inst, integral);
    return op == GLSLstd450Floor || op == GLSLstd450Ceil || op == GLSLstd450Round ||
           op == GLSLstd450RoundEven;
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

// `inst` joins the pieces of x where every varying operand is x or one of its pieces, at least
// one a piece.
void onPieces(std::unordered_map<Id, IntegerCells::Piecewise>& pieceOf, const ir::Instruction& inst,
              const std::unordered_set<Id>& varying) {
    IntegerCells::Piecewise joined;
    std::vector<Id> others;
    bool one = true;
    inst.forEachIdOperand([&](const Id& operand) {
        if (varying.count(operand) == 0) return;
        const auto p = pieceOf.find(operand);
        if (p == pieceOf.end()) {
            others.push_back(operand);
            return;
        }
        if (joined.source != 0 && joined.source != p->second.source) one = false;
        joined.source = p->second.source;
        joined.onCell = joined.onCell || p->second.onCell;
        joined.onFraction = joined.onFraction || p->second.onFraction;
    });
    if (!one || joined.source == 0) return;
    for (const Id other : others) {
        if (other != joined.source) return;
        joined.onFraction = true;  // x itself, as in x - floor(x)
    }
    pieceOf[inst.result] = joined;
}

}  // namespace

IntegerCells integerCells(const ir::Module& module, const ir::Function& function,
                          const std::unordered_set<Id>& varying,
                          const std::unordered_set<Id>& integral) {
    IntegerCells cells;
    std::unordered_map<Id, const ir::Instruction*> definitions;
    std::unordered_set<Id> unevenEdges;
    auto edgeAt = [&](Id x, float offset) {
        const auto [edge, first] = cells.edgeOffset.emplace(x, offset);
        if (!first && edge->second != offset) unevenEdges.insert(x);
    };
    for (const ir::Block& block : function.blocks)
        for (const ir::Instruction& inst : block.body) {
            definitions[inst.result] = &inst;
            if (inst.result == 0 || varying.count(inst.result) == 0) continue;
            // A rounding or fract of a value of x's cells alone is one too; of a value on x's
            // fraction it has jumps within the pieces, and is no piece.
            const bool rounds = isCell(module, inst, integral);
            const bool fraction = onFractionalValue(module, inst, integral) == GLSLstd450Fract;
            const auto onPiece = cells.pieceOf.find(rounds || fraction ? inst.operandWord(2) : 0);
            if (onPiece != cells.pieceOf.end()) {
                if (!onPiece->second.onFraction) cells.pieceOf[inst.result] = onPiece->second;
            } else if (rounds) {
                // floor and ceil jump at the integers, round and roundEven half-way between.
                const std::uint32_t op = inst.operandWord(1);
                edgeAt(inst.operandWord(2),
                       op == GLSLstd450Floor || op == GLSLstd450Ceil ? 0.0F : 0.5F);
                cells.pieceOf[inst.result] = {inst.operandWord(2), true, false};
            } else if (fraction) {
                edgeAt(inst.operandWord(2), 0.0F);
                cells.pieceOf[inst.result] = {inst.operandWord(2), false, true};
                continue;
            }
            if (rounds) {
                cells.cellOf[inst.result] = inst.result;
                continue;
            }
            if (!copyable(inst.opcode)) continue;
            if (!fraction) onPieces(cells.pieceOf, inst, varying);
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
    // Cells of one x with edges at both the integers and the halves: not pieces of one kind.
    std::erase_if(cells.pieceOf,
                  [&](const auto& p) { return unevenEdges.count(p.second.source) != 0; });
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
            const auto reader = cells.pieceOf.find(inst.result);
            inst.forEachIdOperand([&](const Id& operand) {
                const auto p = cells.pieceOf.find(operand);
                if (p == cells.pieceOf.end() || !p->second.onCell || !p->second.onFraction) return;
                if (reader == cells.pieceOf.end() || reader->second.source != p->second.source)
                    cells.pieceFrontier.insert(operand);
            });
        }
    return cells;
}

}  // namespace blc::analysis
