#include "analysis/periodic_angles.hpp"

#include <spirv/unified1/GLSL.std.450.h>

#include <bit>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <unordered_map>
#include <vector>

namespace blc::analysis {
namespace {

using ir::Id;
using spv::Op;

class PeriodicUses {
public:
    PeriodicUses(const ir::Module& module, const ir::Function& function, FunctionFactsOf facts)
        : facts_(facts) {
        std::unordered_set<Id> floats;  // a type is declared before the constants of it
        for (const ir::Instruction& g : module.section(ir::Section::Global))
            if (g.opcode == Op::OpTypeFloat && g.operandWord(0) == 32)
                floats.insert(g.result);
            else if (g.opcode == Op::OpConstant && floats.count(g.type) != 0)
                constants_[g.result] = std::bit_cast<float>(g.operandWord(0));
        for (const ir::Block& b : function.blocks)
            for (const ir::Instruction& inst : b.body)
                for (const ir::Word& w : inst.operands)
                    if (w.isId) {  // an instruction that reads a value twice is one use
                        std::vector<const ir::Instruction*>& uses = uses_[w.value];
                        if (uses.empty() || uses.back() != &inst) uses.push_back(&inst);
                    }
    }

    // Whether every use of `value` is unchanged when it moves by `period` (memoized: uses that
    // meet again would otherwise be walked once per path).
    bool periodic(Id value, double period, unsigned depth = 0) const {
        if (depth > 16) return false;
        const auto known = known_.find({value, period});
        if (known != known_.end()) return known->second;
        bool all = true;
        const auto found = uses_.find(value);
        if (found != uses_.end())
            for (const ir::Instruction* use : found->second)
                if (!periodicUse(*use, value, period, depth)) {
                    all = false;
                    break;
                }
        known_[{value, period}] = all;
        return all;
    }

private:
    bool periodicUse(const ir::Instruction& use, Id value, double period, unsigned depth) const {
        const auto other = [&](std::size_t i) { return use.operandWord(i == 0 ? 1 : 0); };
        switch (use.opcode) {
            case Op::OpFNegate:
            case Op::OpFAdd:
            case Op::OpFSub: return periodic(use.result, period, depth + 1);
            case Op::OpFMul: {
                const std::size_t at = use.operandWord(0) == value ? 0 : 1;
                const auto c = constant(other(at));
                return c && *c != 0.0 && periodic(use.result, period * std::abs(*c), depth + 1);
            }
            case Op::OpFDiv: {
                const auto c = constant(use.operandWord(1));
                return use.operandWord(0) == value && c && *c != 0.0 &&
                       periodic(use.result, period / std::abs(*c), depth + 1);
            }
            case Op::OpFMod: {
                const auto c = constant(use.operandWord(1));
                return use.operandWord(0) == value && c && wholeNumber(period / std::abs(*c));
            }
            case Op::OpExtInst: {
                const std::uint32_t f = use.operandWord(1);
                if (f == GLSLstd450Fma) {  // fma(x, y, z) = x y + z, arguments from word 2
                    if (use.operandWord(4) == value) {
                        if (use.operandWord(2) == value || use.operandWord(3) == value)
                            return false;
                        return periodic(use.result, period, depth + 1);
                    }
                    const bool first = use.operandWord(2) == value;
                    const auto c = constant(use.operandWord(first ? 3 : 2));
                    return c && *c != 0.0 && periodic(use.result, period * std::abs(*c), depth + 1);
                }
                const FunctionFacts* facts = facts_(f);  // sin, cos, fract
                return facts != nullptr && facts->period != 0.0 &&
                       wholeNumber(period / facts->period);
            }
            default: return false;
        }
    }

    std::optional<double> constant(Id id) const {
        const auto c = constants_.find(id);
        if (c == constants_.end() || !std::isfinite(c->second)) return std::nullopt;
        return c->second;
    }

    // A positive whole number, to the precision a float constant gives 2 pi (a shader's
    // 6.2831853 or 3.14159 * 2.0).
    static bool wholeNumber(double q) {
        const double n = std::round(q);
        return n >= 1.0 && std::abs(q - n) <= 1e-5 * n;
    }

    std::unordered_map<Id, float> constants_;
    std::unordered_map<Id, std::vector<const ir::Instruction*>> uses_;
    mutable std::map<std::pair<Id, double>, bool> known_;
    FunctionFactsOf facts_;
};

}  // namespace

std::unordered_set<ir::Id> periodicAngles(const ir::Module& module, const ir::Function& function,
                                          FunctionFactsOf facts) {
    const PeriodicUses uses(module, function, facts);
    std::unordered_set<ir::Id> angles;
    for (const ir::Block& b : function.blocks)
        for (const ir::Instruction& inst : b.body)
            if (inst.opcode == Op::OpExtInst && inst.operandWord(1) == GLSLstd450Atan2 &&
                uses.periodic(inst.result, 2.0 * std::numbers::pi))
                angles.insert(inst.result);
    return angles;
}

}  // namespace blc::analysis
