// Before spirv-opt inlines every call, the size the inlined entry will have is held to the
// limit on the function's size (--max-unrolled): 25 helpers each calling the next twice make
// 2^25 copies, which inlining would build for minutes and gigabytes before any check saw them.
#include "frontend/composer.hpp"
#include "frontend/normalize/step.hpp"

#include <algorithm>
#include <map>

namespace blc::frontend {
namespace {

using spv::Op;

class CheckInlinedSize : public Step {
public:
    std::string name() const override { return "check-inlined-size"; }

    Status run(ir::Module& module, NormalizeContext& context) override {
        limit_ = context.options.maxUnrolledInstructions;
        for (const ir::Function& f : module.functions) functions_[f.def.result] = &f;
        const ir::Function* entry = entryFunction(module);
        if (inlinedSize(*entry) <= limit_) return Status::Ok;
        // The call to blame: from the entry down, the largest call, first in the user's code.
        const ir::Instruction* blame = nullptr;
        const ir::Function* last = entry;  // the deepest function the largest calls lead to
        for (const ir::Function* f = entry; f != nullptr && blame == nullptr; last = f) {
            const ir::Instruction* largest = nullptr;
            for (const ir::Block& b : f->blocks)
                for (const ir::Instruction& inst : b.body)
                    if (inst.opcode == Op::OpFunctionCall &&
                        (largest == nullptr || calleeSize(inst) > calleeSize(*largest)))
                        largest = &inst;
            if (largest == nullptr) break;
            const bool user =
                largest->loc.valid() && module.stringOf(largest->loc.file) != kWrapperName;
            if (user) blame = largest;
            const auto callee = functions_.find(largest->operandWord(0));
            f = callee == functions_.end() ? nullptr : callee->second;
        }
        // No call of the user's: the shader's own body is over the limit. Promotion to SSA
        // values shrinks glslang's code (a load and a store per use of a local), by 2 times on
        // straight-line arithmetic, so a body is refused here only beyond 4 times the limit,
        // before the passes spend most of a minute and gigabytes on it; the checks after
        // unrolling see the rest.
        if (blame == nullptr) return refuseBody(module, *last, context);
        std::string callee = module.nameOf(blame->operandWord(0));
        callee = callee.substr(0, callee.find('('));
        reportAt(module, blame->loc,
                 "inlining every call would give more instructions than the limit of " +
                     std::to_string(limit_) + " (most of it from this call to '" + callee +
                     "'); call fewer functions, or raise the limit with --max-unrolled N",
                 context);
        return Status::Unsupported;
    }

private:
    static constexpr std::uint64_t kBeforePromotion = 4;

    Status refuseBody(const ir::Module& module, const ir::Function& f, NormalizeContext& context) {
        std::uint64_t size = 0;
        for (const ir::Block& b : f.blocks) size += b.body.size() + 1;
        const ir::SourceLoc first = firstUserLocation(module, f);
        if (size / kBeforePromotion <= limit_ || !first.valid()) return Status::Ok;
        std::string name = module.nameOf(f.def.result);
        name = name.substr(0, name.find('('));
        reportAt(module, first,
                 "'" + name + "' has " + std::to_string(size) +
                     " instructions as glslang writes it, more than " +
                     std::to_string(kBeforePromotion) + " times the limit of " +
                     std::to_string(limit_) +
                     " (normalization halves straight-line code); write a shorter function, or "
                     "raise the limit with --max-unrolled N",
                 context);
        return Status::Unsupported;
    }

    std::uint64_t calleeSize(const ir::Instruction& call) {
        const auto callee = functions_.find(call.operandWord(0));
        return callee == functions_.end() ? 0 : inlinedSize(*callee->second);
    }

    // A function's instructions with its calls replaced by their callees', held to just above
    // the limit so that it cannot overflow.
    std::uint64_t inlinedSize(const ir::Function& f) {
        const auto known = sizes_.find(f.def.result);
        if (known != sizes_.end()) return known->second;
        sizes_[f.def.result] = 0;  // a recursive call (glslang refuses them) counts nothing
        std::uint64_t size = 0;
        for (const ir::Block& b : f.blocks) {
            size += b.body.size() + 1;
            for (const ir::Instruction& inst : b.body)
                if (inst.opcode == Op::OpFunctionCall) size += calleeSize(inst);
            size = std::min(size, limit_ == UINT64_MAX ? limit_ : limit_ + 1);
        }
        return sizes_[f.def.result] = size;
    }

    std::uint64_t limit_ = 0;
    std::map<ir::Id, const ir::Function*> functions_;
    std::map<ir::Id, std::uint64_t> sizes_;
};

}  // namespace

std::unique_ptr<Step> makeCheckInlinedSizeStep() { return std::make_unique<CheckInlinedSize>(); }

}  // namespace blc::frontend
