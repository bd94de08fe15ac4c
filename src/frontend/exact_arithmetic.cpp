#include "frontend/exact_arithmetic.hpp"

#include <set>

namespace blc::frontend {
namespace {

bool isFloatArithmetic(spv::Op op) {
    using spv::Op;
    switch (op) {
        case Op::OpFNegate:
        case Op::OpFAdd:
        case Op::OpFSub:
        case Op::OpFMul:
        case Op::OpFDiv:
        case Op::OpFRem:
        case Op::OpFMod:
        case Op::OpVectorTimesScalar:
        case Op::OpMatrixTimesScalar:
        case Op::OpVectorTimesMatrix:
        case Op::OpMatrixTimesVector:
        case Op::OpMatrixTimesMatrix:
        case Op::OpOuterProduct:
        case Op::OpDot: return true;
        default: return false;
    }
}

}  // namespace

void forbidContraction(ir::Module& module) {
    std::vector<ir::Instruction>& annotations = module.section(ir::Section::Annotation);
    std::set<ir::Id> decorated;
    for (const ir::Instruction& a : annotations)
        if (a.opcode == spv::Op::OpDecorate &&
            a.operandWord(1) == static_cast<std::uint32_t>(spv::Decoration::NoContraction))
            decorated.insert(a.operandWord(0));
    for (const ir::Function& f : module.functions)
        for (const ir::Block& b : f.blocks)
            for (const ir::Instruction& inst : b.body)
                if (isFloatArithmetic(inst.opcode) && decorated.insert(inst.result).second) {
                    ir::Instruction d;
                    d.opcode = spv::Op::OpDecorate;
                    d.operands = {
                        {inst.result, true},
                        {static_cast<std::uint32_t>(spv::Decoration::NoContraction), false}};
                    annotations.push_back(std::move(d));
                }
}

}  // namespace blc::frontend
