// Before anything else, no loop may be endless (spirv-opt would drop it and compute what follows
// it, as if it ended). Before unrolling, the unrolled size each loop's trip count promises must
// stay within the limit (unrolling first could take minutes and gigabytes). After unrolling, no
// loop may remain, and the unrolled function must stay within the size limit. A loop that remains
// (neither spirv-opt's unroller nor unroll-loops-with-exits found its counter) is refused at its
// header's line.
#include "frontend/normalize/loops.hpp"
#include "frontend/normalize/step.hpp"
#include "ir/def_use.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

namespace blc::frontend {
namespace {

// A loop's keyword, for the column of its reports: SPIR-V does not say which it was.
const char* const kLoopKeywords = "for|while|do";

std::size_t exitEdges(const Cfg& cfg, const std::set<std::size_t>& loop) {
    std::size_t exits = 0;
    for (std::size_t b : loop) {
        for (std::size_t s : cfg.successors[b]) exits += loop.count(s) ? 0 : 1;
        if (cfg.successors[b].empty()) ++exits;  // a return inside the loop
    }
    return exits;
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
                         context, kLoopKeywords);
                status = Status::Unsupported;
            }
        }
        return status;
    }
};

// a * b, or `ceiling` where it is larger.
std::uint64_t productUpTo(std::uint64_t a, std::uint64_t b, std::uint64_t ceiling) {
    if (a != 0 && b > ceiling / a) return ceiling;
    return std::min(a * b, ceiling);
}

class CheckUnrolledSize : public Step {
public:
    std::string name() const override { return "check-unrolled-size"; }

    Status run(ir::Module& module, NormalizeContext& context) override {
        ir::Function* entry = entryFunction(module);
        const Cfg cfg = buildCfg(*entry);
        const ir::DefUse defs(module);
        const std::uint64_t limit = context.options.maxUnrolledInstructions;
        const std::uint64_t beyond = limit == UINT64_MAX ? limit : limit + 1;  // "over the limit"
        // Each block counts once per iteration of every loop around it.
        std::vector<std::uint64_t> copies(cfg.blocks.size(), 1);
        std::vector<std::size_t> outermost(cfg.blocks.size(), cfg.blocks.size());
        for (auto [latch, header] : cfg.backEdges) {
            const std::set<std::size_t> loop = loopBlocks(cfg, latch, header);
            const std::optional<CountedLoop> counted = countedLoop(cfg, loop, header, defs);
            if (!counted) continue;
            // A do-while's body runs once more than its test holds.
            const std::uint64_t trips =
                std::min(counted->iterations, beyond - 1) + (counted->testsUpdate ? 1 : 0);
            for (std::size_t b : loop) {
                copies[b] = productUpTo(copies[b], std::max<std::uint64_t>(trips, 1), beyond);
                if (outermost[b] == cfg.blocks.size() || loop.count(outermost[b]) != 0)
                    outermost[b] = header;
            }
        }
        // A lower bound of the unrolled size: the loops' control (labels, phis, merges,
        // branches) goes with unrolling, so only the rest counts; the exact size is checked
        // after unrolling (check-loops-unrolled).
        std::uint64_t size = 0;
        std::size_t blame = cfg.blocks.size();
        for (std::size_t b = 0; b < cfg.blocks.size(); ++b) {
            const auto& body = cfg.blocks[b]->body;
            const auto kept = static_cast<std::uint64_t>(
                std::ranges::count_if(body, [](const ir::Instruction& i) {
                    using spv::Op;
                    return i.opcode != Op::OpPhi && i.opcode != Op::OpLoopMerge &&
                           i.opcode != Op::OpSelectionMerge && i.opcode != Op::OpBranch &&
                           i.opcode != Op::OpBranchConditional;
                }));
            size = std::min(size + productUpTo(copies[b], kept, beyond), beyond);
            if (copies[b] > 1 && blame == cfg.blocks.size()) blame = outermost[b];
        }
        if (size <= limit || blame == cfg.blocks.size()) return Status::Ok;
        reportAt(module, loopLocation(cfg, blame),
                 "unrolling this loop would give more instructions than the limit of " +
                     std::to_string(limit) +
                     " (its trip count times its body); use fewer iterations or raise the "
                     "limit with --max-unrolled N",
                 context, kLoopKeywords);
        return Status::Unsupported;
    }
};

class CheckLoopsUnrolled : public Step {
public:
    std::string name() const override { return "check-loops-unrolled"; }

    Status run(ir::Module& module, NormalizeContext& context) override {
        ir::Function* entry = entryFunction(module);
        const Cfg cfg = buildCfg(*entry);
        Status status = Status::Ok;
        for (const auto& backEdge : cfg.backEdges) {
            reportAt(module, loopLocation(cfg, backEdge.second),
                     "loops need a trip count known at compile time: blc unrolls every loop, so "
                     "give it constant bounds (e.g. for (int i = 0; i < 8; ++i)), test the "
                     "counter against a constant in its condition, alone or in an '&&' ('break' "
                     "out for anything else), and do not change the counter in the body",
                     context, kLoopKeywords);
            status = Status::Unsupported;
        }
        if (status != Status::Ok) return status;

        std::size_t size = 0;
        for (const ir::Block& b : entry->blocks) size += b.body.size() + 1;
        if (size > context.options.maxUnrolledInstructions) {
            const std::string limit = std::to_string(context.options.maxUnrolledInstructions);
            if (!context.loops.empty()) {
                reportAt(module, context.loops[0],
                         "unrolling the loops gives " + std::to_string(size) +
                             " instructions, more than the limit of " + limit +
                             "; use fewer iterations or raise the limit with --max-unrolled N",
                         context, kLoopKeywords);
                return Status::Unsupported;
            }
            // No loop: the shader's own code, at its first line.
            reportAt(module, firstUserLocation(module, *entry),
                     "the shader has " + std::to_string(size) +
                         " instructions after inlining, more than the limit of " + limit +
                         "; write it shorter or raise the limit with --max-unrolled N",
                     context);
            return Status::Unsupported;
        }
        return Status::Ok;
    }
};

}  // namespace

std::unique_ptr<Step> makeCheckLoopsEndStep() { return std::make_unique<CheckLoopsEnd>(); }

std::unique_ptr<Step> makeCheckUnrolledSizeStep() { return std::make_unique<CheckUnrolledSize>(); }

std::unique_ptr<Step> makeCheckLoopsUnrolledStep() {
    return std::make_unique<CheckLoopsUnrolled>();
}

}  // namespace blc::frontend
