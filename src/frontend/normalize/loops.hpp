// Loops of a function's control-flow graph, and the loops whose trip count a counter decides:
// what the checks bound before unrolling and what unroll-loops-with-exits copies.
#pragma once

#include "frontend/normalize/cfg.hpp"
#include "ir/def_use.hpp"

#include <cstdint>
#include <optional>
#include <set>
#include <vector>

namespace blc::frontend {

// The blocks of the natural loop of a back edge: the header and all blocks that reach the
// latch without passing through the header.
std::set<std::size_t> loopBlocks(const Cfg& cfg, std::size_t latch, std::size_t header);

// Where a loop is reported: its OpLoopMerge, else its header.
ir::SourceLoc loopLocation(const Cfg& cfg, std::size_t header);

// A loop with a counter: a header phi(init, counter + step) that a branch inside the loop
// compares with a constant, either the counter itself (for, while) or counter + step
// (do-while, whose test follows the update), alone or in an 'and' with other conditions.
struct CountedLoop {
    ir::Id counter = 0;  // the header's phi
    ir::Id update = 0;   // counter + step, the phi's value from the latch
    std::int64_t init = 0;
    std::int64_t step = 0;
    ir::Id test = 0;  // the comparison
    // The 'and's that the branch tests with the comparison in them (i < 8 && d > eps), the
    // branch's condition first: each is false where the comparison fails.
    std::vector<ir::Id> conjunctions;
    spv::Op op = spv::Op::OpNop;
    std::int64_t limit = 0;
    bool testsUpdate = false;
    // How many times the test holds from the first value it sees on: the test fails in
    // iteration `iterations` (counting from 0). UINT64_MAX: it never fails.
    std::uint64_t iterations = 0;

    // The counter's value in iteration k.
    std::int64_t counterAt(std::uint64_t k) const {
        return init + static_cast<std::int64_t>(k) * step;
    }
    // Whether the test holds in iteration k.
    bool holdsAt(std::uint64_t k) const;
};

// The counter of a loop, if it has one; nothing for any other loop.
std::optional<CountedLoop> countedLoop(const Cfg& cfg, const std::set<std::size_t>& loop,
                                       std::size_t header, const ir::DefUse& defs);

}  // namespace blc::frontend
