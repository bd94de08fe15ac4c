#include "codegen/kernel_layout.hpp"

#include "ir/module.hpp"

namespace blc::codegen {

using spv::Op;

ir::Id blockVariable(const ir::Module& module, const std::string& block) {
    ir::Id structType = 0;
    for (const ir::Instruction& n : module.section(ir::Section::DebugName))
        if (n.opcode == Op::OpName && ir::decodeString(n.operands, 1) == block)
            structType = n.operandWord(0);
    for (const ir::Instruction& pointer : module.section(ir::Section::Global)) {
        if (pointer.opcode != Op::OpTypePointer || pointer.operandWord(1) != structType) continue;
        for (const ir::Instruction& v : module.section(ir::Section::Global))
            if (v.opcode == Op::OpVariable && v.type == pointer.result) return v.result;
    }
    return 0;
}

}  // namespace blc::codegen
