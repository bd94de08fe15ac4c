#include "frontend/normalize/cfg.hpp"

namespace blc::frontend {
namespace {

// Cooper, Harvey & Kennedy's iterative dominators for a DAG visited in topological `order`
// (order[0] is the root); preds are indices into the same node space.
std::vector<std::size_t> dominatorsInOrder(const std::vector<std::size_t>& order,
                                           const std::vector<std::vector<std::size_t>>& preds,
                                           std::size_t nodeCount) {
    constexpr std::size_t kNone = static_cast<std::size_t>(-1);
    std::vector<std::size_t> position(nodeCount, kNone);
    for (std::size_t i = 0; i < order.size(); ++i) position[order[i]] = i;
    std::vector<std::size_t> idom(nodeCount, kNone);
    idom[order[0]] = order[0];
    for (std::size_t i = 1; i < order.size(); ++i) {
        const std::size_t node = order[i];
        std::size_t result = kNone;
        for (std::size_t p : preds[node]) {
            if (idom[p] == kNone) continue;
            if (result == kNone) {
                result = p;
                continue;
            }
            std::size_t a = p;
            std::size_t b = result;
            while (a != b) {
                while (position[a] > position[b]) a = idom[a];
                while (position[b] > position[a]) b = idom[b];
            }
            result = a;
        }
        idom[node] = result;
    }
    return idom;
}

}  // namespace

std::vector<ir::Id> branchTargets(const ir::Block& block) {
    const ir::Instruction& t = block.terminator();
    switch (t.opcode) {
        case spv::Op::OpBranch: return {t.operandWord(0)};
        case spv::Op::OpBranchConditional: return {t.operandWord(1), t.operandWord(2)};
        case spv::Op::OpSwitch: {
            std::vector<ir::Id> targets{t.operandWord(1)};
            for (std::size_t i = 2; i < t.operands.size(); ++i)
                if (t.operands[i].isId) targets.push_back(t.operands[i].value);
            return targets;
        }
        default: return {};
    }
}

Cfg buildCfg(ir::Function& function,
             const std::function<std::vector<ir::Id>(const ir::Block&)>& targets) {
    Cfg cfg;
    std::unordered_map<ir::Id, ir::Block*> byId;
    for (ir::Block& b : function.blocks) byId[b.id()] = &b;

    // Iterative depth-first search: post-order, and back edges to blocks on the stack.
    std::vector<ir::Block*> postOrder;
    std::unordered_map<ir::Id, int> state;  // 1 on the stack, 2 finished
    std::vector<std::pair<ir::Block*, std::vector<ir::Id>>> stack;
    std::vector<std::pair<ir::Id, ir::Id>> backEdgeIds;
    if (function.blocks.empty()) return cfg;
    stack.push_back({&function.blocks[0], targets(function.blocks[0])});
    state[function.blocks[0].id()] = 1;
    while (!stack.empty()) {
        auto& [block, pending] = stack.back();
        if (pending.empty()) {
            state[block->id()] = 2;
            postOrder.push_back(block);
            stack.pop_back();
            continue;
        }
        const ir::Id next = pending.back();
        pending.pop_back();
        const int s = state[next];
        if (s == 1) backEdgeIds.push_back({block->id(), next});
        if (s != 0 || !byId.count(next)) continue;
        state[next] = 1;
        stack.push_back({byId[next], targets(*byId[next])});
    }
    cfg.blocks.assign(postOrder.rbegin(), postOrder.rend());
    for (std::size_t i = 0; i < cfg.blocks.size(); ++i) cfg.index[cfg.blocks[i]->id()] = i;
    cfg.successors.resize(cfg.blocks.size());
    cfg.predecessors.resize(cfg.blocks.size());
    for (std::size_t i = 0; i < cfg.blocks.size(); ++i)
        for (ir::Id t : targets(*cfg.blocks[i])) {
            const std::size_t j = cfg.index.at(t);
            bool seen = false;
            for (std::size_t s : cfg.successors[i]) seen = seen || s == j;
            if (seen) continue;
            cfg.successors[i].push_back(j);
            cfg.predecessors[j].push_back(i);
        }
    for (auto [from, to] : backEdgeIds)
        cfg.backEdges.push_back({cfg.index.at(from), cfg.index.at(to)});
    return cfg;
}

std::vector<std::size_t> immediateDominators(const Cfg& cfg) {
    std::vector<std::size_t> order(cfg.blocks.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    return dominatorsInOrder(order, cfg.predecessors, cfg.blocks.size());
}

std::vector<std::size_t> immediatePostDominators(const Cfg& cfg) {
    const std::size_t exit = cfg.blocks.size();
    // In the reversed graph a node's predecessors are its successors; returning blocks lead to
    // the virtual exit.
    std::vector<std::vector<std::size_t>> reversedPreds(exit + 1);
    for (std::size_t i = 0; i < exit; ++i) {
        reversedPreds[i] = cfg.successors[i];
        if (cfg.successors[i].empty()) reversedPreds[i].push_back(exit);
    }
    std::vector<std::size_t> order{exit};
    for (std::size_t i = exit; i-- > 0;) order.push_back(i);
    return dominatorsInOrder(order, reversedPreds, exit + 1);
}

}  // namespace blc::frontend
