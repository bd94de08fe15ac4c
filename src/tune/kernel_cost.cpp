#include "tune/kernel_cost.hpp"

#include <spirv/unified1/spirv.hpp11>

#include <cmath>
#include <vector>

namespace blc::search {

double kernelCost(const std::vector<std::uint32_t>& spirv) {
    using spv::Op;
    constexpr std::size_t kHeaderWords = 5;
    double cost = 0.0;
    double block = 0.0;                 // instructions of the block being read
    std::vector<std::uint32_t> merges;  // the merge blocks of the loops around it
    bool inFunction = false;
    for (std::size_t i = kHeaderWords; i < spirv.size();) {
        const std::uint32_t count = spirv[i] >> 16;
        const auto op = static_cast<Op>(spirv[i] & 0xFFFF);
        if (count == 0) break;  // malformed; the validator would have refused it
        switch (op) {
            case Op::OpFunction: inFunction = true; break;
            case Op::OpFunctionEnd: inFunction = false; break;
            case Op::OpLabel:
                while (!merges.empty() && merges.back() == spirv[i + 1]) merges.pop_back();
                break;
            case Op::OpLoopMerge: merges.push_back(spirv[i + 1]); break;
            case Op::OpLine:
            case Op::OpNoLine:
            case Op::OpSelectionMerge:
            case Op::OpFunctionParameter:
            case Op::OpVariable: break;
            default:
                if (!inFunction) break;
                block += 1.0;
                if (op == Op::OpBranch || op == Op::OpBranchConditional || op == Op::OpSwitch ||
                    op == Op::OpReturn || op == Op::OpReturnValue || op == Op::OpKill ||
                    op == Op::OpUnreachable) {
                    cost += block * std::pow(kLoopTrips, static_cast<double>(merges.size()));
                    block = 0.0;
                }
        }
        i += count;
    }
    return cost;
}

}  // namespace blc::search
