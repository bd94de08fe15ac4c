#include "codegen/inline_calls.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

namespace blc::codegen {
namespace {

using ir::Id;
using spv::Op;

ir::Instruction label(Id id) {
    ir::Instruction inst;
    inst.opcode = Op::OpLabel;
    inst.result = id;
    return inst;
}

class Inliner {
public:
    Inliner(ir::Module& module, ir::Function& entry) : module_(module), entry_(entry) {
        for (const ir::Function& f : module.functions)
            if (f.id() != entry.id()) callees_[f.id()] = &f;
        findArgumentVariables();
    }

    void run() {
        std::vector<ir::Block> blocks;
        for (const ir::Block& block : entry_.blocks) callerBlocks_.insert(block.id());
        for (ir::Block& block : entry_.blocks) split(std::move(block), &blocks);
        std::vector<ir::Instruction>& first = blocks.front().body;
        const auto variablesEnd = std::find_if(
            first.begin(), first.end(), [](const auto& i) { return i.opcode != Op::OpVariable; });
        first.insert(variablesEnd, hoisted_.begin(), hoisted_.end());
        // A block split at its calls ends in its last piece: successors' phis name that piece.
        // (They are the caller's blocks; a callee's phis name its own blocks' copies.)
        for (ir::Block& b : blocks) {
            if (!callerBlocks_.contains(b.id())) continue;
            for (ir::Instruction& phi : b.body) {
                if (phi.opcode != Op::OpPhi) break;
                for (std::size_t i = 1; i < phi.operands.size(); i += 2)
                    if (const auto r = renamed_.find(phi.operands[i].value); r != renamed_.end())
                        phi.operands[i].value = r->second;
            }
        }
        entry_.blocks = std::move(blocks);
        removeInlined();
    }

private:
    // The variables through which the emitter passes arguments: stored once, used only as
    // arguments. The inlined callee reads the stored value instead; variable and store go.
    void findArgumentVariables() {
        std::unordered_map<Id, unsigned> stores;
        std::unordered_set<Id> otherUses;
        for (const ir::Block& b : entry_.blocks)
            for (const ir::Instruction& inst : b.body)
                for (std::size_t i = 0; i < inst.operands.size(); ++i) {
                    if (!inst.operands[i].isId) continue;
                    const Id used = inst.operands[i].value;
                    if (inst.opcode == Op::OpStore && i == 0) {
                        ++stores[used];
                    } else if (inst.opcode != Op::OpFunctionCall || i == 0) {
                        otherUses.insert(used);
                    }
                }
        for (const ir::Instruction& inst : entry_.blocks.front().body) {
            if (inst.opcode != Op::OpVariable) break;
            const auto s = stores.find(inst.result);
            if (s != stores.end() && s->second == 1 && !otherUses.contains(inst.result))
                forwarded_.insert(inst.result);
        }
    }

    Id resolve(Id id) const {
        const auto r = replaced_.find(id);
        return r == replaced_.end() ? id : r->second;
    }

    // Appends `block` to `out`, cut at each call: the callee's blocks go between the pieces.
    void split(ir::Block block, std::vector<ir::Block>* out) {
        const bool loopHeader =
            block.body.size() > 1 && block.body[block.body.size() - 2].opcode == Op::OpLoopMerge;
        ir::Block piece;
        piece.label = block.label;
        for (ir::Instruction& inst : block.body) {
            if (inst.opcode == Op::OpVariable && forwarded_.contains(inst.result)) continue;
            if (inst.opcode == Op::OpStore && forwarded_.contains(inst.operandWord(0))) {
                stored_[inst.operandWord(0)] = resolve(inst.operandWord(1));
                continue;
            }
            inst.forEachIdOperand([&](Id& used) { used = resolve(used); });
            if (inst.opcode != Op::OpFunctionCall) {
                piece.body.push_back(std::move(inst));
                continue;
            }
            if (loopHeader) throw std::logic_error("inlining: a call in a loop header");
            inlineCall(inst, &piece, out);
        }
        if (piece.label.result != block.label.result)
            renamed_[block.label.result] = piece.label.result;
        out->push_back(std::move(piece));
    }

    // Continues *piece with a copy of the callee: its entry block's code goes on in *piece, its
    // return block (the one block that returns) becomes the new *piece, where the caller's code
    // goes on after the call. That block dominates none of the callee's, so it may come last.
    void inlineCall(const ir::Instruction& call, ir::Block* piece, std::vector<ir::Block>* out) {
        const auto found = callees_.find(call.operandWord(0));
        if (found == callees_.end()) throw std::logic_error("inlining: a call of no function");
        const ir::Function& callee = *found->second;
        called_.insert(callee.id());
        std::unordered_map<Id, Id> local;       // the callee's ids -> the caller's
        std::unordered_map<Id, Id> parameters;  // a parameter read from its stored value
        for (std::size_t p = 0; p < callee.params.size(); ++p) {
            const Id argument = call.operandWord(p + 1);
            if (forwarded_.contains(argument)) {
                const auto value = stored_.find(argument);
                if (value == stored_.end())
                    throw std::logic_error("inlining: an argument passed before it is stored");
                parameters[callee.params[p].result] = value->second;
            } else {
                local[callee.params[p].result] = argument;
            }
        }
        auto isForwardedLoad = [&](const ir::Instruction& inst) {
            return inst.opcode == Op::OpLoad && parameters.contains(inst.operandWord(0));
        };
        for (const ir::Block& b : callee.blocks) {
            local[b.id()] = b.id() == callee.blocks.front().id() ? piece->id() : module_.freshId();
            for (const ir::Instruction& inst : b.body)
                if (isForwardedLoad(inst)) {
                    local[inst.result] = parameters.at(inst.operandWord(0));
                } else if (inst.result != 0) {
                    local[inst.result] = module_.freshId();
                }
        }
        std::optional<ir::Block> returnBlock;
        for (const ir::Block& b : callee.blocks) {
            ir::Block copy;
            copy.label = label(local.at(b.id()));
            ir::Block& into = b.id() == callee.blocks.front().id() ? *piece : copy;
            bool returns = false;
            for (const ir::Instruction& original : b.body) {
                if (isForwardedLoad(original)) continue;
                ir::Instruction inst = original;
                inst.loc = call.loc;
                inst.explicitLine = false;
                if (inst.result != 0) inst.result = local.at(inst.result);
                inst.forEachIdOperand([&](Id& used) {
                    if (const auto l = local.find(used); l != local.end()) used = l->second;
                });
                if (inst.opcode == Op::OpReturnValue || inst.opcode == Op::OpReturn) {
                    if (returnBlock)
                        throw std::logic_error("inlining: " + module_.nameOf(callee.id()) +
                                               " returns more than once");
                    if (call.result != 0) replaced_[call.result] = inst.operandWord(0);
                    returns = true;
                } else if (inst.opcode == Op::OpVariable) {
                    hoisted_.push_back(std::move(inst));
                } else {
                    into.body.push_back(std::move(inst));
                }
            }
            if (returns) {
                returnBlock = std::move(into);
            } else if (&into == piece) {
                out->push_back(std::move(*piece));
            } else {
                out->push_back(std::move(copy));
            }
        }
        if (!returnBlock)
            throw std::logic_error("inlining: " + module_.nameOf(callee.id()) + " never returns");
        *piece = std::move(*returnBlock);
    }

    void removeInlined() {
        std::erase_if(module_.functions,
                      [&](const ir::Function& f) { return called_.contains(f.id()); });
        std::erase_if(module_.section(ir::Section::DebugName), [&](const ir::Instruction& name) {
            return called_.contains(name.operandWord(0));
        });
    }

    ir::Module& module_;
    ir::Function& entry_;
    std::unordered_map<Id, const ir::Function*> callees_;
    std::unordered_set<Id> forwarded_;      // argument variables
    std::unordered_map<Id, Id> stored_;     // an argument variable -> the value stored
    std::unordered_map<Id, Id> replaced_;   // a call's result -> the inlined return value
    std::unordered_map<Id, Id> renamed_;    // a split block -> its last piece
    std::vector<ir::Instruction> hoisted_;  // the callees' variables, for the entry block
    std::unordered_set<Id> called_;
    std::unordered_set<Id> callerBlocks_;  // the entry's blocks before inlining
};

}  // namespace

void inlineCalls(ir::Module& module, ir::Id entry) {
    ir::Function* function = module.findFunction(entry);
    if (function == nullptr) throw std::logic_error("inlining: no entry function");
    Inliner(module, *function).run();
}

}  // namespace blc::codegen
