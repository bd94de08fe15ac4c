#include "codegen/dead_code.hpp"

#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace blc::codegen {
namespace {

using ir::Id;
using spv::Op;

bool isAtomic(Op opcode) {
    return (opcode >= Op::OpAtomicLoad && opcode <= Op::OpAtomicXor) ||
           opcode == Op::OpAtomicFlagTestAndSet || opcode == Op::OpAtomicFMinEXT ||
           opcode == Op::OpAtomicFMaxEXT || opcode == Op::OpAtomicFAddEXT;
}

// Whether the instruction goes when nothing kept reads its result: a value, a call of the
// runtime, a Function variable (whose stores go with it); not an atomic.
bool removable(const ir::Instruction& inst) { return inst.result != 0 && !isAtomic(inst.opcode); }

}  // namespace

std::size_t removeDeadCode(ir::Module& module, Id entry) {
    ir::Function* function = module.findFunction(entry);
    if (function == nullptr) return 0;
    std::unordered_map<Id, const ir::Instruction*> definitions;
    std::unordered_set<Id> localVariables;
    std::unordered_map<Id, std::vector<const ir::Instruction*>> storesTo;
    for (const ir::Instruction& p : function->params) definitions[p.result] = &p;
    for (const ir::Block& block : function->blocks)
        for (const ir::Instruction& inst : block.body) {
            if (inst.result != 0) definitions[inst.result] = &inst;
            if (inst.opcode == Op::OpVariable &&
                static_cast<spv::StorageClass>(inst.operandWord(0)) == spv::StorageClass::Function)
                localVariables.insert(inst.result);
            if (inst.opcode == Op::OpStore && localVariables.contains(inst.operandWord(0)))
                storesTo[inst.operandWord(0)].push_back(&inst);
        }

    std::unordered_set<const ir::Instruction*> live;
    std::vector<const ir::Instruction*> work;
    auto mark = [&](const ir::Instruction* inst) {
        if (live.insert(inst).second) work.push_back(inst);
    };
    for (const ir::Block& block : function->blocks)
        for (const ir::Instruction& inst : block.body) {
            const bool localStore =
                inst.opcode == Op::OpStore && localVariables.contains(inst.operandWord(0));
            if (!localStore && !removable(inst)) mark(&inst);
        }
    while (!work.empty()) {
        const ir::Instruction* inst = work.back();
        work.pop_back();
        inst->forEachIdOperand([&](Id used) {
            const auto d = definitions.find(used);
            if (d == definitions.end()) return;  // a global, a type or a label
            mark(d->second);
            if (const auto s = storesTo.find(used); s != storesTo.end())
                for (const ir::Instruction* store : s->second) mark(store);
        });
    }

    std::unordered_set<Id> removed;
    std::unordered_set<Id> uncalled;
    std::unordered_set<Id> stillCalled;
    std::size_t count = 0;
    for (ir::Block& block : function->blocks) {
        std::vector<ir::Instruction> kept;
        kept.reserve(block.body.size());
        for (ir::Instruction& inst : block.body) {
            const bool call = inst.opcode == Op::OpFunctionCall;
            if (live.contains(&inst)) {
                if (call) stillCalled.insert(inst.operandWord(0));
                kept.push_back(std::move(inst));
                continue;
            }
            if (call) uncalled.insert(inst.operandWord(0));
            if (inst.result != 0) removed.insert(inst.result);
            ++count;
        }
        block.body = std::move(kept);
    }
    // The functions only removed calls called: their bodies would otherwise stay in the module.
    for (const Id f : stillCalled) uncalled.erase(f);
    std::erase_if(module.functions,
                  [&](const ir::Function& f) { return uncalled.contains(f.id()); });
    removed.insert(uncalled.begin(), uncalled.end());
    for (const ir::Section section : {ir::Section::DebugName, ir::Section::Annotation}) {
        std::vector<ir::Instruction>& list = module.section(section);
        std::erase_if(list, [&](const ir::Instruction& a) {
            return !a.operands.empty() && removed.contains(a.operandWord(0));
        });
    }
    return count;
}

}  // namespace blc::codegen
