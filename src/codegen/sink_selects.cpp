#include "codegen/sink_selects.hpp"

#include "ir/builder.hpp"

#include <algorithm>
#include <map>
#include <unordered_map>
#include <unordered_set>

namespace blc::codegen {
namespace {

using ir::Id;
using spv::Op;

class SelectSinker {
public:
    SelectSinker(ir::Module& module, std::size_t perCondition, std::size_t total)
        : module_(module),
          builder_(module),
          decorations_(module),
          perCondition_(perCondition),
          total_(total) {
        for (const ir::Instruction& t : module.section(ir::Section::Global)) {
            if (t.opcode == Op::OpTypeVector) width_[t.result] = t.operandWord(1);
            if (t.opcode == Op::OpTypeVector || t.opcode == Op::OpTypeFloat ||
                t.opcode == Op::OpTypeInt || t.opcode == Op::OpTypeBool)
                selectable_.insert(t.result);
        }
    }

    std::size_t run(ir::Block& block, const std::unordered_set<Id>& varying,
                    const std::function<bool(const ir::Instruction&)>& sinkable) {
        const Id boolType = builder_.typeBool();
        for (const ir::Instruction& inst : block.body) {
            definitions_[inst.result] = &inst;
            if (inst.result != 0 && inst.type == boolType) scalarBools_.insert(inst.result);
        }
        std::vector<ir::Instruction> body;
        for (ir::Instruction& inst : block.body) {
            // The condition of the sunk values `inst` reads; 0 for none or several.
            Id condition = 0;
            bool several = false;
            inst.forEachIdOperand([&](Id operand) {
                const auto s = sunk_.find(operand);
                if (s == sunk_.end()) return;
                several = several || (condition != 0 && condition != s->second.condition);
                condition = s->second.condition;
            });
            if (several) condition = 0;
            const Id own = inst.opcode == Op::OpSelect && sinkable(inst)
                               ? scalarCondition(inst.operandWord(0))
                               : 0;
            if (own != 0 && !several && (condition == 0 || condition == own)) {
                sunk_[inst.result] = {own, arm(inst.operandWord(1), own, true),
                                      arm(inst.operandWord(2), own, false), &inst};
                continue;
            }
            // Copied only where the select's arms are all that varies: another varying operand
            // would be taken at its unconditional law on each arm, though it may depend on the
            // condition (a material chosen by the nearer surface, times that surface's light).
            bool alone = true;
            inst.forEachIdOperand([&](Id operand) {
                const auto s = sunk_.find(operand);
                if (varying.count(operand) != 0 &&
                    (s == sunk_.end() || s->second.condition != condition))
                    alone = false;
            });
            if (condition != 0 && alone && selectable_.count(inst.type) != 0 &&
                ir::computesOnly(inst.opcode) && copies_[condition] + 2 <= perCondition_ &&
                made_ + 2 <= total_) {
                const Id a = copy(body, inst, condition, true);
                const Id b = copy(body, inst, condition, false);
                sunk_[inst.result] = {condition, a, b, &inst};
                original_.insert(inst.result);
                copies_[condition] += 2;
                made_ += 2;
                continue;
            }
            inst.forEachIdOperand([&](Id operand) { written(body, operand); });
            body.push_back(inst);
        }
        block.body = std::move(body);
        forgetUnwritten();
        return made_;
    }

private:
    struct Arms {
        Id condition;  // a scalar bool
        Id a, b;       // the value where the condition holds, and where it does not
        const ir::Instruction* original;
    };

    // The scalar bool that `condition` is, or repeats in every component; 0 if none.
    Id scalarCondition(Id condition) const {
        if (scalarBools_.count(condition) != 0) return sunk_.count(condition) ? 0 : condition;
        const auto def = definitions_.find(condition);
        if (def == definitions_.end() || def->second->opcode != Op::OpCompositeConstruct) return 0;
        const Id first = def->second->operandWord(0);
        for (const ir::Word& w : def->second->operands)
            if (w.value != first) return 0;
        return scalarCondition(first);
    }

    // `value` on one arm of `condition`: its copy there if it is sunk under it.
    Id arm(Id value, Id condition, bool holds) const {
        const auto s = sunk_.find(value);
        if (s == sunk_.end() || s->second.condition != condition) return value;
        return holds ? s->second.a : s->second.b;
    }

    Id copy(std::vector<ir::Instruction>& body, const ir::Instruction& inst, Id condition,
            bool holds) {
        ir::Instruction c = inst;
        c.forEachIdOperand([&](Id& operand) { operand = arm(operand, condition, holds); });
        c.result = builder_.freshId();
        decorations_.copy(inst.result, c.result);
        body.push_back(c);
        return c.result;
    }

    // The select of a sunk value's arms, under its own id, for an instruction that reads it.
    void written(std::vector<ir::Instruction>& body, Id value) {
        const auto s = sunk_.find(value);
        if (s == sunk_.end()) return;
        const ir::Instruction& original = *s->second.original;
        if (original.opcode == Op::OpSelect && s->second.a == original.operandWord(1) &&
            s->second.b == original.operandWord(2)) {  // nothing was copied: as it was
            body.push_back(original);
            sunk_.erase(s);
            return;
        }
        Id condition = s->second.condition;
        if (const auto n = width_.find(original.type); n != width_.end()) {
            const auto key = std::make_pair(condition, n->second);
            auto& vector = conditionVectors_[key];
            if (vector == 0) {
                const ir::Instruction c = builder_.make(
                    Op::OpCompositeConstruct, builder_.typeVector(builder_.typeBool(), n->second),
                    std::vector<ir::Word>(n->second, ir::id(condition)), original.loc);
                vector = c.result;
                body.push_back(c);
            }
            condition = vector;
        }
        ir::Instruction select = builder_.make(
            Op::OpSelect, original.type,
            {ir::id(condition), ir::id(s->second.a), ir::id(s->second.b)}, original.loc);
        select.result = value;
        body.push_back(std::move(select));
        sunk_.erase(s);
    }

    // The sunk values that nothing else read are gone, and the rest are selects now: the
    // decorations of their instructions (NoContraction) went to the copies, and the names of
    // the gone ones go too.
    void forgetUnwritten() {
        std::erase_if(module_.section(ir::Section::Annotation), [&](const ir::Instruction& i) {
            return !i.operands.empty() &&
                   (original_.count(i.operandWord(0)) != 0 || sunk_.count(i.operandWord(0)) != 0);
        });
        std::erase_if(module_.section(ir::Section::DebugName), [&](const ir::Instruction& i) {
            return !i.operands.empty() && sunk_.count(i.operandWord(0)) != 0;
        });
    }

    ir::Module& module_;
    ir::Builder builder_;
    ir::DecorationCopier decorations_;
    std::size_t perCondition_;
    std::size_t total_;
    std::size_t made_ = 0;
    std::unordered_map<Id, unsigned> width_;  // vector type -> components
    std::unordered_set<Id> selectable_;       // scalar and vector types: what a select can be
    std::unordered_map<Id, const ir::Instruction*> definitions_;
    std::unordered_set<Id> scalarBools_;
    std::unordered_map<Id, Arms> sunk_;
    std::unordered_set<Id> original_;             // the instructions copied
    std::unordered_map<Id, std::size_t> copies_;  // by condition
    std::map<std::pair<Id, unsigned>, Id> conditionVectors_;
};

}  // namespace

std::size_t sinkSelects(ir::Module& module, ir::Block& block,
                        const std::unordered_set<ir::Id>& varying,
                        const std::function<bool(const ir::Instruction&)>& sinkable,
                        std::size_t perCondition, std::size_t total) {
    return SelectSinker(module, perCondition, total).run(block, varying, sinkable);
}

}  // namespace blc::codegen
