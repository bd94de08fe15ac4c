// Before anything else, no loop may be endless (spirv-opt would drop it and compute what follows
// it, as if it ended). After unrolling, no loop may remain, and the unrolled function must stay
// within the size limit. A remaining loop is refused at its header's line, with the reason
// spirv-opt's unroller gives up on such loops.
#include "frontend/normalize/cfg.hpp"
#include "frontend/normalize/step.hpp"

#include <map>
#include <set>

namespace blc::frontend {
namespace {

// The blocks of the natural loop of a back edge: the header and all blocks that reach the
// latch without passing through the header.
std::set<std::size_t> loopBlocks(const Cfg& cfg, std::size_t latch, std::size_t header) {
    std::set<std::size_t> blocks{header};
    std::vector<std::size_t> work{latch};
    while (!work.empty()) {
        const std::size_t b = work.back();
        work.pop_back();
        if (!blocks.insert(b).second) continue;
        for (std::size_t p : cfg.predecessors[b]) work.push_back(p);
    }
    return blocks;
}

std::size_t exitEdges(const Cfg& cfg, const std::set<std::size_t>& loop) {
    std::size_t exits = 0;
    for (std::size_t b : loop) {
        for (std::size_t s : cfg.successors[b]) exits += loop.count(s) ? 0 : 1;
        if (cfg.successors[b].empty()) ++exits;  // a return inside the loop
    }
    return exits;
}

// Where a loop is reported: its OpLoopMerge, else its header.
ir::SourceLoc loopLocation(const Cfg& cfg, std::size_t header) {
    const ir::Block& h = *cfg.blocks[header];
    ir::SourceLoc loc = h.label.loc;
    for (const ir::Instruction& inst : h.body)
        if (inst.opcode == spv::Op::OpLoopMerge) loc = inst.loc;
    return loc;
}

class CheckLoopsEnd : public Step {
public:
    std::string name() const override { return "check-loops-end"; }

    Status run(ir::Module& module, NormalizeContext& context) override {
        // A branch on a constant takes one side only: while (true) leaves through no edge.
        std::map<ir::Id, bool> constants;
        for (const ir::Instruction& g : module.section(ir::Section::Global))
            if (g.opcode == spv::Op::OpConstantTrue || g.opcode == spv::Op::OpConstantFalse)
                constants[g.result] = g.opcode == spv::Op::OpConstantTrue;
        auto taken = [&](const ir::Block& block) {
            const ir::Instruction& t = block.terminator();
            if (t.opcode == spv::Op::OpBranchConditional) {
                const auto c = constants.find(t.operandWord(0));
                if (c != constants.end())
                    return std::vector<ir::Id>{t.operandWord(c->second ? 1 : 2)};
            }
            return branchTargets(block);
        };
        Status status = Status::Ok;
        for (ir::Function& function : module.functions) {
            const Cfg cfg = buildCfg(function, taken);
            for (auto [latch, header] : cfg.backEdges) {
                if (exitEdges(cfg, loopBlocks(cfg, latch, header)) != 0) continue;
                reportAt(module, loopLocation(cfg, header),
                         "this loop never ends: nothing leaves it (its condition is always true "
                         "and no 'break' or 'return' is reached); give it a bound",
                         context);
                status = Status::Unsupported;
            }
        }
        return status;
    }
};

class CheckLoopsUnrolled : public Step {
public:
    std::string name() const override { return "check-loops-unrolled"; }

    Status run(ir::Module& module, NormalizeContext& context) override {
        ir::Function* entry = entryFunction(module);
        const Cfg cfg = buildCfg(*entry);
        Status status = Status::Ok;
        for (auto [latch, header] : cfg.backEdges) {
            const ir::SourceLoc loc = loopLocation(cfg, header);
            const bool hasExits = exitEdges(cfg, loopBlocks(cfg, latch, header)) > 1;
            reportAt(module, loc,
                     hasExits ? "loops that exit early ('break', or 'return' inside the loop) "
                                "are not supported yet; blc unrolls loops that leave only "
                                "through their condition, so guard the rest of the body with a "
                                "flag instead (if (!done) { ... })"
                              : "loops need a trip count known at compile time; blc unrolls "
                                "every loop, so use constant bounds (e.g. for (int i = 0; i < 8; "
                                "++i)) and do not change the counter in the body",
                     context);
            status = Status::Unsupported;
        }
        if (status != Status::Ok) return status;

        std::size_t size = 0;
        for (const ir::Block& b : entry->blocks) size += b.body.size() + 1;
        if (size > context.options.maxUnrolledInstructions) {
            const ir::SourceLoc loc = context.loops.empty() ? ir::SourceLoc{} : context.loops[0];
            reportAt(module, loc,
                     "unrolling the loops gives " + std::to_string(size) +
                         " instructions, more than the limit of " +
                         std::to_string(context.options.maxUnrolledInstructions) +
                         "; use fewer iterations or raise the limit with --max-unrolled N",
                     context);
            return Status::Unsupported;
        }
        return Status::Ok;
    }
};

}  // namespace

std::unique_ptr<Step> makeCheckLoopsEndStep() { return std::make_unique<CheckLoopsEnd>(); }

std::unique_ptr<Step> makeCheckLoopsUnrolledStep() {
    return std::make_unique<CheckLoopsUnrolled>();
}

}  // namespace blc::frontend
