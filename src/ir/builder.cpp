#include "ir/builder.hpp"

#include <bit>

namespace blc::ir {
namespace {

bool sameOperands(const std::vector<Word>& a, const std::vector<Word>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].value != b[i].value || a[i].isId != b[i].isId) return false;
    return true;
}

bool hasResult(spv::Op opcode) {
    bool result = false;
    bool resultType = false;
    spv::HasResultAndType(opcode, &result, &resultType);
    return result;
}

}  // namespace

Instruction Builder::make(spv::Op opcode, Id type, std::vector<Word> operands, SourceLoc loc) {
    Instruction inst;
    inst.opcode = opcode;
    inst.type = type;
    inst.result = hasResult(opcode) ? freshId() : 0;
    inst.operands = std::move(operands);
    inst.loc = loc;
    return inst;
}

Id Builder::unique(spv::Op opcode, Id type, std::vector<Word> operands) {
    for (const Instruction& g : module_.section(Section::Global))
        if (g.opcode == opcode && g.type == type && sameOperands(g.operands, operands))
            return g.result;
    Instruction inst = make(opcode, type, std::move(operands));
    const Id result = inst.result;
    module_.section(Section::Global).push_back(std::move(inst));
    return result;
}

const Instruction* Builder::findGlobal(Id result) const {
    for (const Instruction& g : module_.section(Section::Global))
        if (g.result == result) return &g;
    return nullptr;
}

Id Builder::typeVoid() { return unique(spv::Op::OpTypeVoid, 0, {}); }
Id Builder::typeBool() { return unique(spv::Op::OpTypeBool, 0, {}); }
Id Builder::typeInt(std::uint32_t width, bool isSigned) {
    return unique(spv::Op::OpTypeInt, 0, {literal(width), literal(isSigned ? 1 : 0)});
}
Id Builder::typeFloat(std::uint32_t width) {
    return unique(spv::Op::OpTypeFloat, 0, {literal(width)});
}
Id Builder::typeVector(Id component, std::uint32_t count) {
    return unique(spv::Op::OpTypeVector, 0, {id(component), literal(count)});
}
Id Builder::typePointer(spv::StorageClass storage, Id pointee) {
    return unique(spv::Op::OpTypePointer, 0,
                  {literal(static_cast<std::uint32_t>(storage)), id(pointee)});
}

Id Builder::constantBool(bool value) {
    return unique(value ? spv::Op::OpConstantTrue : spv::Op::OpConstantFalse, typeBool(), {});
}
Id Builder::constantUInt(std::uint32_t value) { return constant(typeInt(32, false), {value}); }
Id Builder::constantInt(std::int32_t value) {
    return constant(typeInt(32, true), {static_cast<std::uint32_t>(value)});
}
Id Builder::constantFloat(float value) {
    return constant(typeFloat(32), {std::bit_cast<std::uint32_t>(value)});
}
Id Builder::constant(Id type, const std::vector<std::uint32_t>& literalWords) {
    std::vector<Word> operands;
    for (std::uint32_t w : literalWords) operands.push_back(literal(w));
    return unique(spv::Op::OpConstant, type, std::move(operands));
}
Id Builder::constantComposite(Id type, const std::vector<Id>& parts) {
    std::vector<Word> operands;
    for (Id p : parts) operands.push_back(id(p));
    return unique(spv::Op::OpConstantComposite, type, std::move(operands));
}

}  // namespace blc::ir
