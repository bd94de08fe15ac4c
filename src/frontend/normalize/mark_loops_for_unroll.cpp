// spirv-opt's --loop-unroll fully unrolls only loops whose OpLoopMerge asks for it: ask for
// every loop, whether or not the source wrote [[unroll]]. Records each loop's position, so that
// later steps can blame a loop that is gone.
#include "frontend/normalize/step.hpp"

namespace blc::frontend {
namespace {

class MarkLoopsForUnroll : public Step {
public:
    std::string name() const override { return "mark-loops-for-unroll"; }

    Status run(ir::Module& module, NormalizeContext& context) override {
        for (ir::Function& f : module.functions)
            for (ir::Block& b : f.blocks)
                for (ir::Instruction& inst : b.body)
                    if (inst.opcode == spv::Op::OpLoopMerge) {
                        inst.operands.resize(2);  // merge block, continue target
                        inst.operands.push_back(
                            ir::literal(static_cast<std::uint32_t>(spv::LoopControlMask::Unroll)));
                        context.loops.push_back(inst.loc);
                    }
        return Status::Ok;
    }
};

}  // namespace

std::unique_ptr<Step> makeMarkLoopsForUnrollStep() {
    return std::make_unique<MarkLoopsForUnroll>();
}

}  // namespace blc::frontend
