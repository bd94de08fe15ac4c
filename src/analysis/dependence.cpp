#include "analysis/dependence.hpp"

namespace blc::analysis {

std::unordered_set<ir::Id> varyingValues(const ir::Function& function,
                                         const std::set<ir::Id>& sources) {
    std::unordered_set<ir::Id> varying(sources.begin(), sources.end());
    // Straight-line SSA defines every value before its uses, so one pass in order suffices.
    for (const ir::Block& block : function.blocks)
        for (const ir::Instruction& inst : block.body) {
            if (inst.result == 0) continue;
            for (const ir::Word& w : inst.operands)
                if (w.isId && varying.count(w.value) != 0) {
                    varying.insert(inst.result);
                    break;
                }
        }
    for (const ir::Id source : sources) varying.erase(source);  // pointers, not values
    return varying;
}

}  // namespace blc::analysis
