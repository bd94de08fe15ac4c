#include "analysis/integer_cells.hpp"

#include <spirv/unified1/GLSL.std.450.h>

#include <algorithm>
#include <functional>
#include <optional>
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

// The GLSL.std.450 instruction `inst` applies to a float or vector of floats that is not
// `integral` already, or 0.
std::uint32_t onFractionalValue(const ir::Module& module, const ir::Instruction& inst,
                                const std::unordered_set<Id>& integral) {
    if (inst.opcode != Op::OpExtInst || inst.operands.size() != 3) return 0;
    if (floatComponents(module, inst.type) == 0 || integral.count(inst.operandWord(2)) != 0)
        return 0;
    return inst.operandWord(1);
}

// Where a rounding (floor, ceil, round) jumps: at k + offset; none for any other function.
std::optional<float> roundingEdges(FunctionFactsOf facts, std::uint32_t op) {
    const FunctionFacts* f = op == 0 ? nullptr : facts(op);
    return f == nullptr ? std::nullopt : f->stepsAt;
}

// What one component of a value is computed from: nothing varying (cell 0), components
// `read` (bit i: component i) of one cell, or varying values other than one cell's (kOther).
struct Part {
    Id cell = 0;
    std::uint32_t read = 0;
};
constexpr Id kOther = ~Id{0};
using Parts = std::unordered_map<Id, std::vector<Part>>;

Part join(Part a, Part b) {
    if (a.cell == 0) return b;
    if (b.cell == 0 || a.cell == b.cell) return {a.cell, a.read | b.read};
    return {kOther, 0};
}

// Componentwise instructions: component i of the result reads component i of each vector
// operand of the result's width, and all of a scalar one.
bool componentwise(const ir::Instruction& inst, FunctionFactsOf facts) {
    switch (inst.opcode) {
        case Op::OpExtInst: {
            const FunctionFacts* f = facts(inst.operandWord(1));
            return f == nullptr || f->componentwise;
        }
        case Op::OpFAdd:
        case Op::OpFSub:
        case Op::OpFMul:
        case Op::OpFDiv:
        case Op::OpFMod:
        case Op::OpFRem:
        case Op::OpFNegate:
        case Op::OpIAdd:
        case Op::OpISub:
        case Op::OpIMul:
        case Op::OpSDiv:
        case Op::OpUDiv:
        case Op::OpSMod:
        case Op::OpUMod:
        case Op::OpSRem:
        case Op::OpSNegate:
        case Op::OpConvertFToS:
        case Op::OpConvertFToU:
        case Op::OpConvertSToF:
        case Op::OpConvertUToF:
        case Op::OpBitcast:
        case Op::OpBitwiseAnd:
        case Op::OpBitwiseOr:
        case Op::OpBitwiseXor:
        case Op::OpNot:
        case Op::OpShiftLeftLogical:
        case Op::OpShiftRightLogical:
        case Op::OpShiftRightArithmetic:
        case Op::OpSelect:
        case Op::OpVectorTimesScalar:
        case Op::OpCopyObject:
        case Op::OpLogicalAnd:
        case Op::OpLogicalOr:
        case Op::OpLogicalNot:
        case Op::OpLogicalEqual:
        case Op::OpLogicalNotEqual:
        case Op::OpFOrdEqual:
        case Op::OpFOrdNotEqual:
        case Op::OpFOrdLessThan:
        case Op::OpFOrdGreaterThan:
        case Op::OpFOrdLessThanEqual:
        case Op::OpFOrdGreaterThanEqual:
        case Op::OpFUnordEqual:
        case Op::OpFUnordNotEqual:
        case Op::OpFUnordLessThan:
        case Op::OpFUnordGreaterThan:
        case Op::OpFUnordLessThanEqual:
        case Op::OpFUnordGreaterThanEqual:
        case Op::OpIEqual:
        case Op::OpINotEqual:
        case Op::OpSLessThan:
        case Op::OpSGreaterThan:
        case Op::OpSLessThanEqual:
        case Op::OpSGreaterThanEqual:
        case Op::OpULessThan:
        case Op::OpUGreaterThan:
        case Op::OpULessThanEqual:
        case Op::OpUGreaterThanEqual: return true;
        default: return false;
    }
}

// What each component of `inst`'s result (`n` of them) is computed from, by its operands'
// (`of`): composites pick components, componentwise instructions keep them apart, and any other
// instruction joins everything its operands are computed from.
std::vector<Part> partsOf(const ir::Instruction& inst, unsigned n,
                          const std::function<std::vector<Part>(Id)>& of, FunctionFactsOf facts) {
    std::vector<Part> out(n);
    std::vector<Part> all;  // the operands' components one after the other
    switch (inst.opcode) {
        case Op::OpCompositeExtract:
            all = of(inst.operandWord(0));
            if (inst.operands.size() == 2 && n == 1 && inst.operandWord(1) < all.size())
                return {all[inst.operandWord(1)]};
            break;
        case Op::OpVectorShuffle:
            all = of(inst.operandWord(0));
            for (const Part p : of(inst.operandWord(1))) all.push_back(p);
            for (unsigned c = 0; c < n && c + 2 < inst.operands.size(); ++c)
                if (inst.operandWord(c + 2) < all.size()) out[c] = all[inst.operandWord(c + 2)];
            return out;
        case Op::OpCompositeConstruct:
            for (const ir::Word& part : inst.operands)
                for (const Part p : of(part.value)) all.push_back(p);
            if (all.size() == n) return all;
            break;
        default: {
            bool apart = componentwise(inst, facts);
            inst.forEachIdOperand([&](Id operand) {
                const std::vector<Part> parts = of(operand);
                for (const Part p : parts) all.push_back(p);
                if (parts.size() == n || parts.size() == 1)
                    for (unsigned c = 0; c < n; ++c)
                        out[c] = join(out[c], parts[parts.size() == n ? c : 0]);
                else if (std::any_of(parts.begin(), parts.end(),
                                     [](Part p) { return p.cell != 0; }))
                    apart = false;
            });
            if (apart) return out;
        }
    }
    Part every;
    for (const Part p : all) every = join(every, p);
    return std::vector<Part>(n, every);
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
                          const std::unordered_set<Id>& integral, FunctionFactsOf facts) {
    IntegerCells cells;
    std::unordered_map<Id, const ir::Instruction*> definitions;
    std::unordered_set<Id> unevenEdges;
    auto edgeAt = [&](Id x, float offset) {
        const auto [edge, first] = cells.edgeOffset.emplace(x, offset);
        if (!first && edge->second != offset) unevenEdges.insert(x);
    };
    // The components of each value; of a type: a vector's count, else 1.
    std::unordered_map<Id, unsigned> widthOfType;
    std::unordered_map<Id, unsigned> width;
    for (const ir::Instruction& t : module.section(ir::Section::Global)) {
        if (t.opcode == Op::OpTypeVector) widthOfType[t.result] = t.operandWord(1);
        if (t.type != 0) width[t.result] = widthOfType.count(t.type) ? widthOfType[t.type] : 1;
    }
    auto widthOf = [&](Id value) {
        const auto w = width.find(value);
        return w == width.end() ? 1U : w->second;
    };
    Parts parts;
    auto partsOfValue = [&](Id value) {
        const auto p = parts.find(value);
        if (p != parts.end()) return p->second;
        return std::vector<Part>(widthOf(value), {varying.count(value) ? kOther : 0, 0});
    };
    for (const ir::Block& block : function.blocks)
        for (const ir::Instruction& inst : block.body) {
            definitions[inst.result] = &inst;
            if (inst.type != 0)
                width[inst.result] = widthOfType.count(inst.type) ? widthOfType[inst.type] : 1;
            if (inst.result == 0 || varying.count(inst.result) == 0) continue;
            // A rounding or fract of a value of x's cells alone is one too; of a value on x's
            // fraction it has jumps within the pieces, and is no piece. Pieces are of a float
            // or vec2: 6 nodes per component.
            const std::uint32_t op = onFractionalValue(module, inst, integral);
            const std::optional<float> edges = roundingEdges(facts, op);
            const bool cellular = edges.has_value();
            const bool narrow = op != 0 && floatComponents(module, inst.type) <= 2;
            const bool fraction = narrow && op == GLSLstd450Fract;
            const auto onPiece =
                cells.pieceOf.find(narrow && (cellular || fraction) ? inst.operandWord(2) : 0);
            if (onPiece != cells.pieceOf.end()) {
                if (!onPiece->second.onFraction) cells.pieceOf[inst.result] = onPiece->second;
            } else if (cellular && narrow) {
                edgeAt(inst.operandWord(2), *edges);
                cells.pieceOf[inst.result] = {inst.operandWord(2), true, false};
            } else if (fraction && cells.cellOf.count(inst.operandWord(2)) == 0) {
                edgeAt(inst.operandWord(2), 0.0F);
                cells.pieceOf[inst.result] = {inst.operandWord(2), false, true};
                continue;
            }
            if (cellular) {
                cells.cellOf[inst.result] = inst.result;
                for (unsigned c = 0; c < widthOf(inst.result); ++c)
                    parts[inst.result].push_back({inst.result, 1U << c});
                cells.cellComponents[inst.result] = (1U << widthOf(inst.result)) - 1;
                continue;
            }
            if (!ir::computesOnly(inst.opcode)) continue;
            if (!fraction) onPieces(cells.pieceOf, inst, varying);
            const std::vector<Part>& computed = parts[inst.result] =
                partsOf(inst, widthOf(inst.result), partsOfValue, facts);
            // Of one cell if every varying component is of it; partly if some are.
            Part whole;
            bool other = false;
            std::unordered_set<Id> some;
            for (const Part p : computed) {
                whole = join(whole, p);
                other = other || p.cell == kOther;
                if (p.cell != 0 && p.cell != kOther) some.insert(p.cell);
            }
            if (whole.cell != 0 && whole.cell != kOther) {
                cells.cellOf[inst.result] = whole.cell;
                cells.cellComponents[inst.result] = whole.read;
            } else if (other && !some.empty()) {
                cells.partlyOf[inst.result] = {some.begin(), some.end()};
            }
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
