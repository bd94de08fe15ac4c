// Definitions and uses of ids, as a snapshot of a module: rebuild it after editing the module.
#pragma once

#include "ir/module.hpp"

#include <unordered_map>
#include <vector>

namespace blc::ir {

class DefUse {
public:
    explicit DefUse(Module& module);

    // The instruction that defines an id, or nullptr (ids of OpString, labels and functions
    // count as definitions too).
    Instruction* def(Id value) const;
    // Every instruction that names the id as an operand or as its result type.
    const std::vector<Instruction*>& uses(Id value) const;

    // Rewrites every use of `from` into `to` (the snapshot's use lists are updated).
    void replaceAllUses(Id from, Id to);

private:
    std::unordered_map<Id, Instruction*> defs_;
    std::unordered_map<Id, std::vector<Instruction*>> uses_;
    static const std::vector<Instruction*> kNoUses;
};

}  // namespace blc::ir
