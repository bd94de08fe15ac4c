// Before anything else, no loop may be endless (spirv-opt would drop it and compute what follows
// it, as if it ended). Before unrolling, the unrolled size each loop's trip count promises must
// stay within the limit (unrolling first could take minutes and gigabytes). After unrolling, no
// loop may remain, and the unrolled function must stay within the size limit. A remaining loop is
// refused at its header's line, with the reason spirv-opt's unroller gives up on such loops.
#include "frontend/normalize/cfg.hpp"
#include "frontend/normalize/step.hpp"
#include "ir/def_use.hpp"

#include <algorithm>
#include <map>
#include <optional>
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

// A 32-bit integer constant's value.
std::optional<std::int64_t> integerConstant(const ir::DefUse& defs, ir::Id id) {
    const ir::Instruction* c = defs.def(id);
    if (c == nullptr || c->opcode != spv::Op::OpConstant || c->operands.size() != 1)
        return std::nullopt;
    const ir::Instruction* type = defs.def(c->type);
    if (type == nullptr || type->opcode != spv::Op::OpTypeInt || type->operandWord(0) != 32)
        return std::nullopt;
    const std::uint32_t word = c->operandWord(0);
    return type->operandWord(1) == 1 ? std::int64_t{static_cast<std::int32_t>(word)}
                                     : std::int64_t{word};
}

// How often `counter <op> limit` holds for counter = init, init + step, ...: the closed form of
// the count, so that neither a large count nor a condition that always holds takes time (the
// latter is UINT64_MAX). Nothing for a comparison that is not one of these.
std::optional<std::uint64_t> iterations(spv::Op op, std::int64_t init, std::int64_t step,
                                        std::int64_t limit) {
    using spv::Op;
    constexpr std::uint64_t kEndless = UINT64_MAX;
    // Steps needed to cover `distance` (> 0) moving by `step` towards it.
    auto steps = [&](std::int64_t distance, std::int64_t towards) -> std::uint64_t {
        if (distance <= 0) return 0;
        if (towards <= 0) return kEndless;
        return static_cast<std::uint64_t>((distance + towards - 1) / towards);
    };
    switch (op) {
        case Op::OpSLessThan:
        case Op::OpULessThan: return steps(limit - init, step);
        case Op::OpSLessThanEqual:
        case Op::OpULessThanEqual: return steps(limit - init + 1, step);
        case Op::OpSGreaterThan:
        case Op::OpUGreaterThan: return steps(init - limit, -step);
        case Op::OpSGreaterThanEqual:
        case Op::OpUGreaterThanEqual: return steps(init - limit + 1, -step);
        case Op::OpINotEqual: {
            const std::int64_t distance = limit - init;
            if (distance == 0) return 0;
            return distance % step == 0 && distance / step > 0
                       ? static_cast<std::uint64_t>(distance / step)
                       : kEndless;
        }
        default: return std::nullopt;
    }
}

// The trip count of a loop whose header holds a counter phi(init, counter + step) compared with
// a constant by the branch that leaves the loop; nothing for any other loop (spirv-opt will not
// unroll it, and check-loops-unrolled says so).
std::optional<std::uint64_t> tripCount(const Cfg& cfg, const std::set<std::size_t>& loop,
                                       std::size_t header, const ir::DefUse& defs) {
    using spv::Op;
    for (const ir::Instruction& phi : cfg.blocks[header]->body) {
        if (phi.opcode != Op::OpPhi || phi.operands.size() != 4) continue;
        std::optional<std::int64_t> init;
        std::optional<std::int64_t> step;
        for (std::size_t i = 0; i < 4; i += 2) {
            const bool inside = loop.count(cfg.index.at(phi.operandWord(i + 1))) != 0;
            const ir::Id value = phi.operandWord(i);
            if (!inside) init = integerConstant(defs, value);
            const ir::Instruction* update = defs.def(value);
            if (inside && update != nullptr &&
                (update->opcode == Op::OpIAdd || update->opcode == Op::OpISub) &&
                update->operandWord(0) == phi.result) {
                step = integerConstant(defs, update->operandWord(1));
                if (step && update->opcode == Op::OpISub) step = -*step;
            }
        }
        if (!init || !step || *step == 0) continue;
        // The comparison of the counter with a constant that a branch out of the loop tests.
        for (std::size_t b : loop) {
            const ir::Instruction& branch = cfg.blocks[b]->body.back();
            if (branch.opcode != Op::OpBranchConditional) continue;
            const ir::Instruction* test = defs.def(branch.operandWord(0));
            if (test == nullptr || test->operands.size() != 2 || test->operandWord(0) != phi.result)
                continue;
            const std::optional<std::int64_t> limit = integerConstant(defs, test->operandWord(1));
            if (!limit) continue;
            if (const auto trips = iterations(test->opcode, *init, *step, *limit)) return trips;
        }
    }
    return std::nullopt;
}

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
            const std::optional<std::uint64_t> trips = tripCount(cfg, loop, header, defs);
            if (!trips) continue;
            for (std::size_t b : loop) {
                copies[b] = productUpTo(copies[b], std::max<std::uint64_t>(*trips, 1), beyond);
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
                 context);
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

std::unique_ptr<Step> makeCheckUnrolledSizeStep() { return std::make_unique<CheckUnrolledSize>(); }

std::unique_ptr<Step> makeCheckLoopsUnrolledStep() {
    return std::make_unique<CheckLoopsUnrolled>();
}

}  // namespace blc::frontend
