#include "ir/def_use.hpp"

#include <algorithm>

namespace blc::ir {

const std::vector<Instruction*> DefUse::kNoUses;

DefUse::DefUse(Module& module) {
    module.forEachInstruction([&](Instruction& inst) {
        if (inst.result != 0) defs_[inst.result] = &inst;
        inst.forEachIdOperand([&](Id used) {
            auto& list = uses_[used];
            if (list.empty() || list.back() != &inst) list.push_back(&inst);
        });
    });
}

Instruction* DefUse::def(Id value) const {
    auto it = defs_.find(value);
    return it == defs_.end() ? nullptr : it->second;
}

const std::vector<Instruction*>& DefUse::uses(Id value) const {
    auto it = uses_.find(value);
    return it == uses_.end() ? kNoUses : it->second;
}

void DefUse::replaceAllUses(Id from, Id to) {
    auto it = uses_.find(from);
    if (it == uses_.end() || from == to) return;
    std::vector<Instruction*> moved = std::move(it->second);
    uses_.erase(it);
    auto& target = uses_[to];
    for (Instruction* user : moved) {
        user->forEachIdOperand([&](Id& operand) {
            if (operand == from) operand = to;
        });
        if (std::find(target.begin(), target.end(), user) == target.end()) target.push_back(user);
    }
}

}  // namespace blc::ir
