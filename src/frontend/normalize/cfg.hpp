// The control-flow graph of a function: blocks reachable from the entry, in reverse post-order,
// with back edges, dominators and post-dominators.
#pragma once

#include "ir/module.hpp"

#include <cstddef>
#include <functional>
#include <unordered_map>
#include <vector>

namespace blc::frontend {

struct Cfg {
    std::vector<ir::Block*> blocks;  // reverse post-order; blocks[0] is the entry
    std::unordered_map<ir::Id, std::size_t> index;
    std::vector<std::vector<std::size_t>> successors;
    std::vector<std::vector<std::size_t>> predecessors;
    std::vector<std::pair<std::size_t, std::size_t>> backEdges;  // (from, to = loop header)

    bool acyclic() const { return backEdges.empty(); }
};

// The labels a block may branch to.
std::vector<ir::Id> branchTargets(const ir::Block& block);

// `targets` gives each block's successors (by default branchTargets).
Cfg buildCfg(ir::Function& function,
             const std::function<std::vector<ir::Id>(const ir::Block&)>& targets = branchTargets);

// Immediate dominator of each block (the entry's is itself), for an acyclic CFG.
std::vector<std::size_t> immediateDominators(const Cfg& cfg);

// Immediate post-dominator of each block for an acyclic CFG; cfg.blocks.size() stands for the
// virtual exit that every returning block leads to.
std::vector<std::size_t> immediatePostDominators(const Cfg& cfg);

}  // namespace blc::frontend
