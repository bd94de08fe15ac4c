// If-conversion of the whole (acyclic) entry function into one block. Every instruction is
// speculated; each OpPhi becomes a chain of OpSelect on the conditions under which its incoming
// edges are taken. Those conditions are taken relative to the phi block's immediate dominator,
// so a structured if/else becomes select(c, a, b) whatever it is nested in: later rules read
// selects as mixtures, and an extra "and" with an enclosing condition would count it twice.
// Writes to memory are not speculated: they must execute on every path.
#include "frontend/normalize/cfg.hpp"
#include "frontend/normalize/step.hpp"

#include "ir/builder.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <unordered_map>
#include <unordered_set>

namespace blc::frontend {
namespace {

using ir::Id;
using spv::Op;

// A boolean that is either known at compile time or an SSA value.
struct Condition {
    Id value = 0;  // 0: constant
    bool constant = true;

    static Condition always() { return {0, true}; }
    static Condition never() { return {0, false}; }
    static Condition of(Id v) { return {v, false}; }
    bool isAlways() const { return value == 0 && constant; }
    bool isNever() const { return value == 0 && !constant; }
};

bool hasSideEffects(Op op) {
    switch (op) {
        case Op::OpStore:
        case Op::OpCopyMemory:
        case Op::OpImageWrite:
        case Op::OpFunctionCall:
        case Op::OpControlBarrier:
        case Op::OpMemoryBarrier: return true;
        default: return false;
    }
}

class Flattener {
public:
    Flattener(ir::Module& module, ir::Function& function, NormalizeContext& context)
        : module_(module), function_(function), context_(context), builder_(module) {}

    Status run() {
        cfg_ = buildCfg(function_, [this](const ir::Block& b) { return liveTargets(b); });
        if (!cfg_.acyclic()) {
            context_.sink({Severity::Error, "", 0, 0, "flatten-branches: the CFG has a cycle"});
            return Status::Internal;
        }
        if (cfg_.blocks.size() == 1) return Status::Ok;
        idom_ = immediateDominators(cfg_);
        ipdom_ = immediatePostDominators(cfg_);
        relative_.resize(cfg_.blocks.size());

        std::optional<ir::Instruction> returnInst;
        for (std::size_t x = 0; x < cfg_.blocks.size(); ++x) {
            ir::Block& block = *cfg_.blocks[x];
            const Op end = block.terminator().opcode;
            if (end == Op::OpUnreachable) continue;  // never executes: nothing after uses it
            for (ir::Instruction& inst : block.body) {
                if (inst.opcode == Op::OpPhi) {
                    flattenPhi(x, inst);
                } else if (inst.opcode == Op::OpSelectionMerge || inst.opcode == Op::OpLoopMerge ||
                           ir::isBlockTerminator(inst.opcode)) {
                    continue;
                } else {
                    if (hasSideEffects(inst.opcode) && !postDominates(x, 0)) {
                        reportAt(module_, inst.loc,
                                 "a write to memory under a condition cannot be flattened; "
                                 "compute the value to write with ?: and write it "
                                 "unconditionally",
                                 context_);
                        return Status::Unsupported;
                    }
                    emit(std::move(inst));
                }
            }
            if (end == Op::OpReturn || end == Op::OpReturnValue) {
                if (returnInst) {
                    context_.sink({Severity::Error, "", 0, 0,
                                   "flatten-branches: more than one return (merge-return did "
                                   "not run)"});
                    return Status::Internal;
                }
                returnInst = block.terminator();
            }
        }
        if (!returnInst) {
            context_.sink({Severity::Error, "", 0, 0, "flatten-branches: no return"});
            return Status::Internal;
        }
        emit(std::move(*returnInst));

        forgetDropped();
        ir::Block merged;
        merged.label = function_.blocks[0].label;
        merged.body = std::move(out_);
        function_.blocks.clear();
        function_.blocks.push_back(std::move(merged));
        return Status::Ok;
    }

private:
    std::optional<bool> constantBool(Id value) const {
        const ir::Instruction* def = builder_.findGlobal(value);
        if (def == nullptr) return std::nullopt;
        if (def->opcode == Op::OpConstantTrue) return true;
        if (def->opcode == Op::OpConstantFalse) return false;
        return std::nullopt;
    }

    std::optional<std::uint32_t> constantWord(Id value) const {
        const ir::Instruction* def = builder_.findGlobal(value);
        if (def == nullptr || def->opcode != Op::OpConstant || def->operands.size() != 1)
            return std::nullopt;
        return def->operandWord(0);
    }

    // Branch targets with branches on constants folded, so that dead arms are not flattened.
    std::vector<Id> liveTargets(const ir::Block& block) const {
        const ir::Instruction& t = block.terminator();
        if (t.opcode == Op::OpBranchConditional)
            if (auto c = constantBool(t.operandWord(0))) return {t.operandWord(*c ? 1 : 2)};
        if (t.opcode == Op::OpSwitch)
            if (auto selector = constantWord(t.operandWord(0))) {
                for (std::size_t i = 2; i + 1 < t.operands.size(); i += 2)
                    if (t.operandWord(i) == *selector) return {t.operandWord(i + 1)};
                return {t.operandWord(1)};
            }
        return branchTargets(block);
    }

    bool postDominates(std::size_t x, std::size_t y) const {
        const std::size_t exit = cfg_.blocks.size();
        for (std::size_t b = y; b != exit; b = ipdom_[b])
            if (b == x) return true;
        return false;
    }

    // Names and decorations (NoContraction) of what was not emitted: blocks that never run,
    // phis that became other values.
    void forgetDropped() {
        std::unordered_set<Id> dropped;
        for (const ir::Block& b : function_.blocks)
            for (const ir::Instruction& inst : b.body)
                if (inst.result != 0) dropped.insert(inst.result);
        for (const ir::Instruction& inst : out_) dropped.erase(inst.result);
        for (const ir::Section s : {ir::Section::DebugName, ir::Section::Annotation})
            std::erase_if(module_.section(s), [&](const ir::Instruction& inst) {
                return !inst.operands.empty() && inst.operands[0].isId &&
                       dropped.contains(inst.operandWord(0));
            });
    }

    void emit(ir::Instruction inst) {
        inst.forEachIdOperand([&](Id& operand) {
            auto it = substitute_.find(operand);
            if (it != substitute_.end()) operand = it->second;
        });
        out_.push_back(std::move(inst));
    }

    Id boolType() { return builder_.typeBool(); }

    Condition logical(Op op, Condition a, Condition b, const ir::SourceLoc& loc) {
        const bool isAnd = op == Op::OpLogicalAnd;
        for (int pass = 0; pass < 2; ++pass, std::swap(a, b)) {
            if (a.value != 0) continue;
            if (a.constant == isAnd) return b;  // and(true, b) = b; or(false, b) = b
            return a;                           // and(false, b) = false; or(true, b) = true
        }
        ir::Instruction inst =
            builder_.make(op, boolType(), {ir::id(a.value), ir::id(b.value)}, loc);
        const Id result = inst.result;
        emit(std::move(inst));
        return Condition::of(result);
    }

    Condition negate(Condition a, const ir::SourceLoc& loc) {
        if (a.value == 0) return {0, !a.constant};
        auto it = negated_.find(a.value);
        if (it != negated_.end()) return Condition::of(it->second);
        ir::Instruction inst = builder_.make(Op::OpLogicalNot, boolType(), {ir::id(a.value)}, loc);
        const Id result = inst.result;
        emit(std::move(inst));
        negated_[a.value] = result;
        negationOf_[result] = a.value;
        return Condition::of(result);
    }

    Condition caseMatches(const ir::Instruction& sw, std::uint32_t literal) {
        const Id selector = sw.operandWord(0);
        auto key = std::make_pair(selector, literal);
        auto it = caseEquals_.find(key);
        if (it != caseEquals_.end()) return Condition::of(it->second);
        const ir::Instruction* selectorDef = nullptr;
        for (const ir::Instruction& i : out_)
            if (i.result == selector) selectorDef = &i;
        const Id type = selectorDef != nullptr ? selectorDef->type : builder_.typeInt(32, false);
        const Id constant = builder_.constant(type, {literal});
        ir::Instruction inst =
            builder_.make(Op::OpIEqual, boolType(), {ir::id(selector), ir::id(constant)}, sw.loc);
        const Id result = inst.result;
        emit(std::move(inst));
        caseEquals_[key] = result;
        return Condition::of(result);
    }

    // The condition under which block `from` branches to block `to`, given that `from` runs.
    Condition edgeCondition(std::size_t from, std::size_t to) {
        const ir::Instruction& t = cfg_.blocks[from]->terminator();
        const Id target = cfg_.blocks[to]->id();
        if (cfg_.successors[from].size() == 1) return Condition::always();
        if (t.opcode == Op::OpBranchConditional) {
            const Condition c = Condition::of(t.operandWord(0));
            return t.operandWord(1) == target ? c : negate(c, t.loc);
        }
        // OpSwitch: one of the cases that lead here matched, or none matched and this is the
        // default.
        Condition result = Condition::never();
        Condition anyCase = Condition::never();
        for (std::size_t i = 2; i + 1 < t.operands.size(); i += 2) {
            const Condition match = caseMatches(t, t.operandWord(i));
            if (t.operandWord(i + 1) == target)
                result = logical(Op::OpLogicalOr, result, match, t.loc);
            if (t.operandWord(1) == target)
                anyCase = logical(Op::OpLogicalOr, anyCase, match, t.loc);
        }
        if (t.operandWord(1) == target)
            result = logical(Op::OpLogicalOr, result, negate(anyCase, t.loc), t.loc);
        return result;
    }

    // The condition under which block x runs, given that its dominator d runs.
    Condition relativeCondition(std::size_t d, std::size_t x) {
        if (x == d) return Condition::always();
        auto& memo = relative_[d];
        auto it = memo.find(x);
        if (it != memo.end()) return it->second;
        Condition result = Condition::never();
        if (postDominates(x, idom_[x])) {
            result = relativeCondition(d, idom_[x]);
        } else {
            for (std::size_t p : cfg_.predecessors[x]) {
                const Condition reach = relativeCondition(d, p);
                const Condition edge = edgeCondition(p, x);
                result = logical(
                    Op::OpLogicalOr, result,
                    logical(Op::OpLogicalAnd, reach, edge, cfg_.blocks[p]->terminator().loc),
                    cfg_.blocks[p]->terminator().loc);
            }
        }
        memo[x] = result;
        return result;
    }

    // select(c, a, b) for any value type; vectors need a vector of conditions in SPIR-V 1.3,
    // and composites are selected member by member.
    Id select(Id type, Condition c, Id a, Id b, const ir::SourceLoc& loc, Id result) {
        if (c.isAlways() || c.isNever()) {
            const Id chosen = c.isAlways() ? a : b;
            if (result != 0) substitute_[result] = chosen;
            return chosen;
        }
        if (auto it = negationOf_.find(c.value); it != negationOf_.end()) {
            c = Condition::of(it->second);  // select(!c, a, b) = select(c, b, a)
            std::swap(a, b);
        }
        const ir::Instruction* typeDef = builder_.findGlobal(type);
        auto finish = [&](ir::Instruction inst) {
            if (result != 0) inst.result = result;
            const Id r = inst.result;
            emit(std::move(inst));
            return r;
        };
        if (typeDef != nullptr && typeDef->opcode == Op::OpTypeVector) {
            const std::uint32_t n = typeDef->operandWord(1);
            std::vector<ir::Word> parts(n, ir::id(c.value));
            ir::Instruction splat =
                builder_.make(Op::OpCompositeConstruct, builder_.typeVector(boolType(), n),
                              std::move(parts), loc);
            const Id mask = splat.result;
            emit(std::move(splat));
            return finish(
                builder_.make(Op::OpSelect, type, {ir::id(mask), ir::id(a), ir::id(b)}, loc));
        }
        if (typeDef != nullptr &&
            (typeDef->opcode == Op::OpTypeStruct || typeDef->opcode == Op::OpTypeArray)) {
            std::vector<Id> memberTypes;
            if (typeDef->opcode == Op::OpTypeStruct) {
                for (const ir::Word& w : typeDef->operands) memberTypes.push_back(w.value);
            } else {
                const std::uint32_t length = constantWord(typeDef->operandWord(1)).value_or(0);
                memberTypes.assign(length, typeDef->operandWord(0));
            }
            std::vector<ir::Word> members;
            for (std::uint32_t m = 0; m < memberTypes.size(); ++m) {
                ir::Instruction ea = builder_.make(Op::OpCompositeExtract, memberTypes[m],
                                                   {ir::id(a), ir::literal(m)}, loc);
                ir::Instruction eb = builder_.make(Op::OpCompositeExtract, memberTypes[m],
                                                   {ir::id(b), ir::literal(m)}, loc);
                const Id ma = ea.result;
                const Id mb = eb.result;
                emit(std::move(ea));
                emit(std::move(eb));
                members.push_back(ir::id(select(memberTypes[m], c, ma, mb, loc, 0)));
            }
            return finish(builder_.make(Op::OpCompositeConstruct, type, std::move(members), loc));
        }
        return finish(
            builder_.make(Op::OpSelect, type, {ir::id(c.value), ir::id(a), ir::id(b)}, loc));
    }

    void flattenPhi(std::size_t x, const ir::Instruction& phi) {
        // Incoming (value, predecessor) pairs along edges that can still be taken.
        std::vector<std::pair<Id, std::size_t>> incoming;
        for (std::size_t i = 0; i + 1 < phi.operands.size(); i += 2) {
            auto it = cfg_.index.find(phi.operandWord(i + 1));
            if (it == cfg_.index.end()) continue;
            bool live = false;
            for (std::size_t s : cfg_.successors[it->second]) live = live || s == x;
            if (live) incoming.push_back({phi.operandWord(i), it->second});
        }
        auto resolved = [&](Id v) {
            auto it = substitute_.find(v);
            return it == substitute_.end() ? v : it->second;
        };
        // An undefined value may be any other: merge-return leaves one for the paths that do not
        // return, and as an operand of a mixture it would make the whole mixture undefined.
        auto undefined = [&](const std::pair<Id, std::size_t>& in) {
            const ir::Instruction* def = builder_.findGlobal(resolved(in.first));
            return def != nullptr && def->opcode == Op::OpUndef;
        };
        if (!std::ranges::all_of(incoming, undefined)) std::erase_if(incoming, undefined);
        if (incoming.size() == 1) {
            substitute_[phi.result] = resolved(incoming[0].first);
            return;
        }
        const std::size_t d = idom_[x];
        Id value = resolved(incoming.back().first);
        for (std::size_t i = incoming.size() - 1; i-- > 0;) {
            const auto [v, p] = incoming[i];
            const Condition taken =
                logical(Op::OpLogicalAnd, relativeCondition(d, p), edgeCondition(p, x), phi.loc);
            value = select(phi.type, taken, resolved(v), value, phi.loc, i == 0 ? phi.result : 0);
        }
    }

    ir::Module& module_;
    ir::Function& function_;
    NormalizeContext& context_;
    ir::Builder builder_;
    Cfg cfg_;
    std::vector<std::size_t> idom_;
    std::vector<std::size_t> ipdom_;
    std::vector<std::unordered_map<std::size_t, Condition>> relative_;
    std::unordered_map<Id, Id> negated_;     // condition -> its negation
    std::unordered_map<Id, Id> negationOf_;  // negation -> the condition
    std::map<std::pair<Id, std::uint32_t>, Id> caseEquals_;
    std::unordered_map<Id, Id> substitute_;
    std::vector<ir::Instruction> out_;
};

class FlattenBranches : public Step {
public:
    std::string name() const override { return "flatten-branches"; }

    Status run(ir::Module& module, NormalizeContext& context) override {
        return Flattener(module, *entryFunction(module), context).run();
    }
};

}  // namespace

std::unique_ptr<Step> makeFlattenBranchesStep() { return std::make_unique<FlattenBranches>(); }

}  // namespace blc::frontend
