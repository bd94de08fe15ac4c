#include "frontend/normalize/loops.hpp"

#include <algorithm>

namespace blc::frontend {
namespace {

using spv::Op;

// A 32-bit integer constant's value.
std::optional<std::int64_t> integerConstant(const ir::DefUse& defs, ir::Id id) {
    const ir::Instruction* c = defs.def(id);
    if (c == nullptr || c->opcode != Op::OpConstant || c->operands.size() != 1) return std::nullopt;
    const ir::Instruction* type = defs.def(c->type);
    if (type == nullptr || type->opcode != Op::OpTypeInt || type->operandWord(0) != 32)
        return std::nullopt;
    const std::uint32_t word = c->operandWord(0);
    return type->operandWord(1) == 1 ? std::int64_t{static_cast<std::int32_t>(word)}
                                     : std::int64_t{word};
}

bool isCounterComparison(Op op) {
    switch (op) {
        case Op::OpSLessThan:
        case Op::OpULessThan:
        case Op::OpSLessThanEqual:
        case Op::OpULessThanEqual:
        case Op::OpSGreaterThan:
        case Op::OpUGreaterThan:
        case Op::OpSGreaterThanEqual:
        case Op::OpUGreaterThanEqual:
        case Op::OpINotEqual: return true;
        default: return false;
    }
}

// How often `counter <op> limit` holds for counter = first, first + step, ...: the closed form
// of the count, so that neither a large count nor a condition that always holds takes time
// (the latter is UINT64_MAX).
std::uint64_t iterations(Op op, std::int64_t first, std::int64_t step, std::int64_t limit) {
    constexpr std::uint64_t kEndless = UINT64_MAX;
    // Steps needed to cover `distance` (> 0) moving by `step` towards it.
    auto steps = [&](std::int64_t distance, std::int64_t towards) -> std::uint64_t {
        if (distance <= 0) return 0;
        if (towards <= 0) return kEndless;
        return static_cast<std::uint64_t>((distance + towards - 1) / towards);
    };
    switch (op) {
        case Op::OpSLessThan:
        case Op::OpULessThan: return steps(limit - first, step);
        case Op::OpSLessThanEqual:
        case Op::OpULessThanEqual: return steps(limit - first + 1, step);
        case Op::OpSGreaterThan:
        case Op::OpUGreaterThan: return steps(first - limit, -step);
        case Op::OpSGreaterThanEqual:
        case Op::OpUGreaterThanEqual: return steps(first - limit + 1, -step);
        default: {  // OpINotEqual
            const std::int64_t distance = limit - first;
            if (distance == 0) return 0;
            return distance % step == 0 && distance / step > 0
                       ? static_cast<std::uint64_t>(distance / step)
                       : kEndless;
        }
    }
}

// The operands of `value` if it is a && b: an OpLogicalAnd, or the phi of a short circuit,
// phi(a from P, b from Q) where P branches on a to the phi's block when it fails (glslang's form
// where b is not trivial to evaluate). Q is where b's evaluation ends: P's other target, or a
// block after it where b branches itself (b = c || d). The phi's block merges that selection, so
// every path from P's other target reaches it through Q.
std::optional<std::pair<ir::Id, ir::Id>> conjunctionOperands(const Cfg& cfg, const ir::DefUse& defs,
                                                             ir::Id value) {
    const ir::Instruction* def = defs.def(value);
    if (def == nullptr) return std::nullopt;
    if (def->opcode == Op::OpLogicalAnd) return std::pair{def->operandWord(0), def->operandWord(1)};
    if (def->opcode != Op::OpPhi || def->operands.size() != 4) return std::nullopt;
    // The phi's block is the one P branches to when a fails.
    auto holdsPhi = [&](ir::Id label) {
        const auto block = cfg.index.find(label);
        return block != cfg.index.end() &&
               std::ranges::any_of(cfg.blocks[block->second]->body,
                                   [&](const ir::Instruction& inst) { return &inst == def; });
    };
    for (std::size_t i = 0; i < 4; i += 2) {
        const auto from = cfg.index.find(def->operandWord(i + 1));
        if (from == cfg.index.end()) continue;
        const ir::Instruction& branch = cfg.blocks[from->second]->terminator();
        const std::size_t other = 2 - i;
        if (branch.opcode == Op::OpBranchConditional &&
            branch.operandWord(0) == def->operandWord(i) && holdsPhi(branch.operandWord(2)) &&
            branch.operandWord(1) != branch.operandWord(2))
            return std::pair{def->operandWord(i), def->operandWord(other)};
    }
    return std::nullopt;
}

}  // namespace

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

ir::SourceLoc loopLocation(const Cfg& cfg, std::size_t header) {
    const ir::Block& h = *cfg.blocks[header];
    ir::SourceLoc loc = h.label.loc;
    for (const ir::Instruction& inst : h.body)
        if (inst.opcode == Op::OpLoopMerge) loc = inst.loc;
    return loc;
}

bool CountedLoop::holdsAt(std::uint64_t k) const {
    const std::int64_t value = counterAt(testsUpdate ? k + 1 : k);
    switch (op) {
        case Op::OpSLessThan:
        case Op::OpULessThan: return value < limit;
        case Op::OpSLessThanEqual:
        case Op::OpULessThanEqual: return value <= limit;
        case Op::OpSGreaterThan:
        case Op::OpUGreaterThan: return value > limit;
        case Op::OpSGreaterThanEqual:
        case Op::OpUGreaterThanEqual: return value >= limit;
        default: return value != limit;  // OpINotEqual
    }
}

std::optional<CountedLoop> countedLoop(const Cfg& cfg, const std::set<std::size_t>& loop,
                                       std::size_t header, const ir::DefUse& defs) {
    for (const ir::Instruction& phi : cfg.blocks[header]->body) {
        if (phi.opcode != Op::OpPhi || phi.operands.size() != 4) continue;
        CountedLoop counted;
        counted.counter = phi.result;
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
                counted.update = value;
            }
        }
        if (!init || !step || *step == 0) continue;
        counted.init = *init;
        counted.step = *step;
        // The comparison of the counter (or its update) with a constant that a branch in the
        // loop tests: one that leaves the loop if there is one (a test that guards a 'continue'
        // or part of the body does not end the loop).
        auto leaves = [&](std::size_t b) {
            for (std::size_t s : cfg.successors[b])
                if (loop.count(s) == 0) return true;
            return false;
        };
        std::vector<std::size_t> branches;
        for (std::size_t b : loop)
            if (leaves(b)) branches.push_back(b);
        for (std::size_t b : loop)
            if (!leaves(b)) branches.push_back(b);
        // `value` compares the counter or its update with a constant.
        auto comparesCounter = [&](ir::Id value) {
            const ir::Instruction* test = defs.def(value);
            return test != nullptr && isCounterComparison(test->opcode) &&
                   test->operands.size() == 2 &&
                   (test->operandWord(0) == counted.counter ||
                    test->operandWord(0) == counted.update) &&
                   integerConstant(defs, test->operandWord(1));
        };
        for (std::size_t b : branches) {
            const ir::Instruction& branch = cfg.blocks[b]->body.back();
            if (branch.opcode != Op::OpBranchConditional) continue;
            // Down the 'and's to the comparison, each 'and' taking the operand that leads to it.
            ir::Id condition = branch.operandWord(0);
            counted.conjunctions.clear();
            for (auto operands = conjunctionOperands(cfg, defs, condition);
                 operands && !comparesCounter(condition);
                 operands = conjunctionOperands(cfg, defs, condition)) {
                counted.conjunctions.push_back(condition);
                const bool leftLeads = comparesCounter(operands->first) ||
                                       conjunctionOperands(cfg, defs, operands->first);
                condition = leftLeads ? operands->first : operands->second;
            }
            if (!comparesCounter(condition)) continue;
            const ir::Instruction* test = defs.def(condition);
            const ir::Id compared = test->operandWord(0);
            const std::optional<std::int64_t> limit = integerConstant(defs, test->operandWord(1));
            counted.test = test->result;
            counted.op = test->opcode;
            counted.limit = *limit;
            counted.testsUpdate = compared == counted.update;
            counted.iterations =
                iterations(counted.op, counted.testsUpdate ? *init + *step : *init, *step, *limit);
            return counted;
        }
    }
    return std::nullopt;
}

}  // namespace blc::frontend
