// Unrolls the counted loops that spirv-opt's unroller leaves: loops left by 'break' (a return
// inside a loop is one after merge-return), loops with 'continue', and do-while loops, whose
// test reads the counter after its update. Iteration k becomes a copy of the loop's blocks in
// which the counter, its update and its test are constants; the copies chain through their back
// edges, and their exits reach the loop's merge block through joins nested as if/else would nest
// them (joinExits). The result is acyclic but not structured: flatten-branches turns it into
// selects whatever its shape. The innermost loop goes first, so that an outer loop copies
// unrolled ones.
#include "frontend/normalize/loops.hpp"
#include "frontend/normalize/step.hpp"

#include "ir/builder.hpp"

#include <algorithm>
#include <set>
#include <unordered_map>

namespace blc::frontend {
namespace {

using ir::Id;
using spv::Op;

class LoopUnroller {
public:
    LoopUnroller(ir::Module& module, ir::Function& function, const Cfg& cfg, std::size_t latch,
                 std::size_t header)
        : module_(module),
          function_(function),
          cfg_(cfg),
          builder_(module),
          header_(header),
          latch_(latch) {
        for (const ir::Instruction& inst : cfg.blocks[header]->body)
            if (inst.opcode == Op::OpLoopMerge) merge_ = inst.operandWord(0);
        if (merge_ != 0) loop_ = region();
    }

    // Unrolls the loop if it is counted within `limit` iterations and leaves only to its merge
    // block; false (nothing changed) otherwise.
    bool run(std::uint64_t limit) {
        if (loop_.empty()) return false;
        const ir::DefUse defs(module_);
        const std::optional<CountedLoop> counted = countedLoop(cfg_, loop_, header_, defs);
        if (!counted || counted->iterations >= limit) return false;
        counted_ = *counted;
        if (!leavesOnlyToMerge() || !lastIterationLeaves()) return false;
        copies_ = counted_.iterations + 1;
        for (const ir::Block& b : function_.blocks)
            if (inLoop(b.id())) body_.push_back(&b);
        assignIds();
        substituteCounter();
        std::vector<std::vector<ir::Block>> copies(copies_);
        for (std::uint64_t k = 0; k < copies_; ++k)
            for (const ir::Block* b : body_) copies[k].push_back(copyBlock(*b, k));
        copyDecorations();
        forgetRemoved();
        std::vector<ir::Block> joins = joinExits(copies);
        std::vector<ir::Block> unrolled;
        for (std::vector<ir::Block>& copy : copies)
            for (ir::Block& b : copy) unrolled.push_back(std::move(b));
        for (ir::Block& join : joins) unrolled.push_back(std::move(join));
        replaceBlocks(std::move(unrolled));
        return true;
    }

private:
    // The blocks the header reaches before the merge block: the natural loop and the blocks
    // that leave it by 'break'. Empty if another block enters them.
    std::set<std::size_t> region() const {
        std::set<std::size_t> blocks{header_};
        std::vector<std::size_t> work{header_};
        while (!work.empty()) {
            const std::size_t b = work.back();
            work.pop_back();
            for (std::size_t s : cfg_.successors[b])
                if (cfg_.blocks[s]->id() != merge_ && blocks.insert(s).second) work.push_back(s);
        }
        for (std::size_t b : blocks)
            for (std::size_t p : cfg_.predecessors[b])
                if (b != header_ && blocks.count(p) == 0) return {};
        return blocks;
    }

    bool inLoop(Id label) const {
        const auto it = cfg_.index.find(label);
        return it != cfg_.index.end() && loop_.count(it->second) != 0;
    }

    bool leavesOnlyToMerge() const {
        for (std::size_t b : loop_) {
            const Op end = cfg_.blocks[b]->terminator().opcode;
            if (end == Op::OpReturn || end == Op::OpReturnValue || end == Op::OpKill) return false;
            for (std::size_t s : cfg_.successors[b])
                if (loop_.count(s) == 0 && cfg_.blocks[s]->id() != merge_) return false;
        }
        return true;
    }

    // The 'and' of the test with other conditions, which is false where the test fails.
    bool conjunction(Id value) const {
        return std::ranges::count(counted_.conjunctions, value) != 0;
    }

    // The blocks a block may branch to in iteration k, where the test is a constant.
    std::vector<Id> targetsAt(const ir::Block& block, std::uint64_t k) const {
        const ir::Instruction& t = block.terminator();
        if (t.opcode == Op::OpBranchConditional && t.operandWord(0) == counted_.test)
            return {t.operandWord(counted_.holdsAt(k) ? 1 : 2)};
        if (t.opcode == Op::OpBranchConditional && conjunction(t.operandWord(0)) &&
            !counted_.holdsAt(k))
            return {t.operandWord(2)};
        return branchTargets(block);
    }

    // In the iteration where the test fails, no path may lead back to the header: else the
    // test does not decide the trip count (it guards something else), and the copies would end
    // where the loop goes on.
    bool lastIterationLeaves() const {
        const Id header = cfg_.blocks[header_]->id();
        std::vector<Id> work{header};
        std::set<Id> seen{header};
        while (!work.empty()) {
            const ir::Block& b = *cfg_.blocks[cfg_.index.at(work.back())];
            work.pop_back();
            for (Id target : targetsAt(b, counted_.iterations)) {
                if (target == header) return false;
                if (inLoop(target) && seen.insert(target).second) work.push_back(target);
            }
        }
        return true;
    }

    // Copy 0 keeps the loop's ids; the others take fresh ones.
    void assignIds() {
        maps_.resize(copies_);
        for (std::uint64_t k = 0; k < copies_; ++k)
            for (const ir::Block* b : body_) {
                maps_[k][b->id()] = k == 0 ? b->id() : module_.freshId();
                for (const ir::Instruction& inst : b->body)
                    if (inst.result != 0)
                        maps_[k][inst.result] = k == 0 ? inst.result : module_.freshId();
            }
    }

    Id resolve(std::uint64_t k, Id value) const {
        const auto it = maps_[k].find(value);
        return it == maps_[k].end() ? value : it->second;
    }

    // The header's phis take the value from before the loop (copy 0) or from the previous
    // copy's latch; the counter, its update and its test are constants.
    void substituteCounter() {
        const ir::DefUse defs(module_);
        const Id type = defs.def(counted_.counter)->type;
        auto integer = [&](std::int64_t v) {
            return builder_.constant(type, {static_cast<std::uint32_t>(v)});
        };
        const Id latchLabel = cfg_.blocks[latch_]->id();
        for (std::uint64_t k = 0; k < copies_; ++k) {
            for (const ir::Instruction& phi : cfg_.blocks[header_]->body) {
                if (phi.opcode != Op::OpPhi) continue;
                for (std::size_t i = 0; i + 1 < phi.operands.size(); i += 2) {
                    const bool fromLatch = phi.operandWord(i + 1) == latchLabel;
                    if (fromLatch == (k == 0)) continue;
                    maps_[k][phi.result] =
                        k == 0 ? phi.operandWord(i) : resolve(k - 1, phi.operandWord(i));
                }
            }
            maps_[k][counted_.counter] = integer(counted_.counterAt(k));
            maps_[k][counted_.update] = integer(counted_.counterAt(k + 1));
            maps_[k][counted_.test] = builder_.constantBool(counted_.holdsAt(k));
            if (!counted_.holdsAt(k))
                for (const Id a : counted_.conjunctions) maps_[k][a] = builder_.constantBool(false);
        }
    }

    // Whether copy k replaces `result` by a constant.
    bool substituted(Id result, std::uint64_t k) const {
        return result == counted_.counter || result == counted_.update || result == counted_.test ||
               (conjunction(result) && !counted_.holdsAt(k));
    }

    ir::Block copyBlock(const ir::Block& block, std::uint64_t k) {
        const Id header = cfg_.blocks[header_]->id();
        const bool isHeader = block.id() == header;
        ir::Block copy;
        copy.label = block.label;
        copy.label.result = resolve(k, block.id());
        for (const ir::Instruction& inst : block.body) {
            if (isHeader && (inst.opcode == Op::OpPhi || inst.opcode == Op::OpLoopMerge)) continue;
            if (substituted(inst.result, k)) continue;
            ir::Instruction c = inst;
            if (c.result != 0) c.result = resolve(k, c.result);
            const bool terminator = ir::isBlockTerminator(c.opcode);
            c.forEachIdOperand([&](Id& operand) {
                // The back edge goes on to the next copy's header.
                if (terminator && operand == header)
                    operand = k + 1 < copies_ ? resolve(k + 1, header) : merge_;
                else
                    operand = resolve(k, operand);
            });
            // The last copy's back edge is never taken (lastIterationLeaves).
            if (c.opcode == Op::OpBranch && k + 1 == copies_ && inst.operandWord(0) == header)
                c = builder_.make(Op::OpUnreachable, 0, {}, inst.loc);
            copy.body.push_back(std::move(c));
        }
        return copy;
    }

    // Decorations of the loop's results (NoContraction under --exact or 'precise') hold for
    // their copies too.
    void copyDecorations() {
        std::vector<ir::Instruction>& annotations = module_.section(ir::Section::Annotation);
        const std::size_t count = annotations.size();
        for (std::size_t a = 0; a < count; ++a) {
            if (annotations[a].opcode != Op::OpDecorate) continue;
            const Id target = annotations[a].operandWord(0);
            if (!maps_[0].contains(target) || substituted(target, 0) || headerPhi(target)) continue;
            for (std::uint64_t k = 1; k < copies_; ++k) {
                if (substituted(target, k)) continue;
                ir::Instruction d = annotations[a];
                d.operands[0].value = resolve(k, target);
                annotations.push_back(std::move(d));
            }
        }
    }

    // The header's phis become the previous copy's values, which have decorations of their own.
    bool headerPhi(Id value) const {
        return std::ranges::any_of(cfg_.blocks[header_]->body, [&](const ir::Instruction& phi) {
            return phi.opcode == Op::OpPhi && phi.result == value;
        });
    }

    // Names and decorations of what no copy keeps: the header's phis, the update, the test (and
    // its 'and's if the first copy leaves).
    void forgetRemoved() {
        std::set<Id> removed{counted_.update, counted_.test};
        if (!counted_.holdsAt(0))
            removed.insert(counted_.conjunctions.begin(), counted_.conjunctions.end());
        for (const ir::Instruction& phi : cfg_.blocks[header_]->body)
            if (phi.opcode == Op::OpPhi) removed.insert(phi.result);
        for (const ir::Section s : {ir::Section::DebugName, ir::Section::Annotation})
            std::erase_if(module_.section(s), [&](const ir::Instruction& inst) {
                return !inst.operands.empty() && inst.operands[0].isId &&
                       removed.contains(inst.operandWord(0));
            });
    }

    // A value that leaves the loop: a merge phi's incoming values by exit, or a value from
    // inside the loop that is read after it.
    struct Outflow {
        Id type = 0;
        std::unordered_map<Id, Id> byExit;  // exit block -> value, in the loop's ids
        Id value = 0;                       // else the same value from every exit
        Id result = 0;                      // the outermost join's phi
        Id from(Id exit) const { return value != 0 ? value : byExit.at(exit); }
    };

    // Each live exit of each copy goes to a join block of its own, which continues into the
    // join of the exit before it (in the same copy, else in the copy before); the first exit of
    // copy 0 goes on to the merge block. So the exits nest as if/else would: a join's
    // immediate dominator lies in its own copy, past the exits before it, and flatten-branches
    // makes each join select(this exit is taken, its value, the later exits' value), with the
    // condition of that one copy's test alone, not of every copy before it.
    std::vector<ir::Block> joinExits(std::vector<std::vector<ir::Block>>& copies) {
        ir::Block* merge = nullptr;
        for (ir::Block& b : function_.blocks)
            if (b.id() == merge_) merge = &b;
        std::vector<std::size_t> exits;  // indices into body_, in reverse post-order
        for (std::size_t i = 0; i < body_.size(); ++i)
            if (std::ranges::count(branchTargets(*body_[i]), merge_) != 0) exits.push_back(i);
        std::ranges::sort(exits, {}, [&](std::size_t i) { return cfg_.index.at(body_[i]->id()); });

        std::vector<Outflow> outflows;
        std::vector<ir::Instruction*> mergePhis;
        for (ir::Instruction& phi : merge->body) {
            if (phi.opcode != Op::OpPhi) continue;
            Outflow o{phi.type, {}, 0, module_.freshId()};
            std::vector<ir::Word> kept;
            for (std::size_t i = 0; i + 1 < phi.operands.size(); i += 2) {
                if (inLoop(phi.operandWord(i + 1)))
                    o.byExit[phi.operandWord(i + 1)] = phi.operandWord(i);
                else
                    kept.insert(kept.end(), {phi.operands[i], phi.operands[i + 1]});
            }
            kept.push_back(ir::id(o.result));
            phi.operands = std::move(kept);  // the outermost join's label follows
            outflows.push_back(std::move(o));
            mergePhis.push_back(&phi);
        }
        const ir::DefUse defs(module_);
        std::unordered_map<Id, Id> readAfter;  // a value from inside the loop -> its phi
        for (ir::Block& b : function_.blocks) {
            if (inLoop(b.id())) continue;
            for (ir::Instruction& inst : b.body) {
                if (&b == merge && inst.opcode == Op::OpPhi) continue;
                inst.forEachIdOperand([&](Id& operand) {
                    if (!maps_[0].contains(operand) || inLoop(operand)) return;
                    auto [it, added] = readAfter.try_emplace(operand, 0);
                    if (added) {
                        outflows.push_back(
                            {defs.def(operand)->type, {}, operand, module_.freshId()});
                        it->second = outflows.back().result;
                    }
                    operand = it->second;
                });
            }
        }

        std::vector<ir::Block> joins;  // innermost first
        for (std::uint64_t k = copies_; k-- > 0;)
            for (std::size_t e = exits.size(); e-- > 0;) {
                const ir::Block& exit = *body_[exits[e]];
                if (std::ranges::count(targetsAt(exit, k), merge_) == 0) continue;
                ir::Block join;
                join.label = builder_.make(Op::OpLabel, 0, {}, merge->label.loc);
                ir::Block& from = copies[k][exits[e]];
                from.terminator().forEachIdOperand([&](Id& target) {
                    if (target == merge_) target = join.id();
                });
                for (const Outflow& o : outflows) {
                    std::vector<ir::Word> incoming{ir::id(resolve(k, o.from(exit.id()))),
                                                   ir::id(from.id())};
                    if (!joins.empty()) {
                        const std::size_t inner = join.body.size();
                        incoming.insert(incoming.end(), {ir::id(joins.back().body[inner].result),
                                                         ir::id(joins.back().id())});
                    }
                    // The select this phi becomes is the exit's: its 'break' or 'return'.
                    join.body.push_back(builder_.make(Op::OpPhi, o.type, std::move(incoming),
                                                      from.terminator().loc));
                }
                if (!joins.empty())
                    joins.back().body.push_back(
                        builder_.make(Op::OpBranch, 0, {ir::id(join.id())}, merge->label.loc));
                joins.push_back(std::move(join));
            }
        ir::Block& outermost = joins.back();
        for (std::size_t o = 0; o < outflows.size(); ++o)
            outermost.body[o].result = outflows[o].result;
        outermost.body.push_back(
            builder_.make(Op::OpBranch, 0, {ir::id(merge_)}, merge->label.loc));
        for (ir::Instruction* phi : mergePhis) phi->operands.push_back(ir::id(outermost.id()));
        return joins;
    }

    // The copies stand where the loop's blocks stood.
    void replaceBlocks(std::vector<ir::Block> unrolled) {
        std::vector<ir::Block> blocks;
        bool placed = false;
        for (ir::Block& b : function_.blocks) {
            if (!inLoop(b.id())) {
                blocks.push_back(std::move(b));
                continue;
            }
            if (placed) continue;
            placed = true;
            blocks.insert(blocks.end(), std::make_move_iterator(unrolled.begin()),
                          std::make_move_iterator(unrolled.end()));
        }
        function_.blocks = std::move(blocks);
    }

    ir::Module& module_;
    ir::Function& function_;
    const Cfg& cfg_;
    ir::Builder builder_;
    std::size_t header_;
    std::size_t latch_;
    std::set<std::size_t> loop_;
    CountedLoop counted_;
    Id merge_ = 0;
    std::uint64_t copies_ = 0;
    std::vector<const ir::Block*> body_;            // the loop's blocks in function order
    std::vector<std::unordered_map<Id, Id>> maps_;  // per copy: the loop's ids -> the copy's
};

class UnrollLoopsWithExits : public Step {
public:
    std::string name() const override { return "unroll-loops-with-exits"; }

    Status run(ir::Module& module, NormalizeContext& context) override {
        ir::Function& entry = *entryFunction(module);
        for (;;) {
            const Cfg cfg = buildCfg(entry);
            // The smallest loop holds no other: the innermost goes first.
            std::optional<std::pair<std::size_t, std::size_t>> innermost;
            std::size_t size = SIZE_MAX;
            for (auto [latch, header] : cfg.backEdges) {
                const std::size_t blocks = loopBlocks(cfg, latch, header).size();
                if (blocks < size) innermost = {latch, header}, size = blocks;
            }
            // A loop that cannot be unrolled is left for check-loops-unrolled to report.
            if (!innermost || !LoopUnroller(module, entry, cfg, innermost->first, innermost->second)
                                   .run(context.options.maxUnrolledInstructions))
                return Status::Ok;
        }
    }
};

}  // namespace

std::unique_ptr<Step> makeUnrollLoopsWithExitsStep() {
    return std::make_unique<UnrollLoopsWithExits>();
}

}  // namespace blc::frontend
