#include "analysis/shared_residuals.hpp"

#include <spirv/unified1/GLSL.std.450.h>

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>

namespace blc::analysis {
namespace {

using ir::Id;
using spv::Op;

// The values whose residuals a value carries, as indices of their instructions in the body,
// ascending; held to the latest kLongest so that a sum of thousands of terms stays linear.
using Carried = std::vector<unsigned>;
constexpr std::size_t kLongest = 64;

// Whether `inst` is affine in its varying operands, so that it only scales and adds their
// residuals: sums, negation, composites and swizzles, products and quotients by deterministic
// values, a select on a deterministic condition.
bool affine(const ir::Instruction& inst, const std::unordered_set<Id>& varying,
            FunctionFactsOf facts) {
    const auto varies = [&](std::size_t i) { return varying.count(inst.operandWord(i)) != 0; };
    switch (inst.opcode) {
        case Op::OpFAdd:
        case Op::OpFSub:
        case Op::OpFNegate:
        case Op::OpCompositeConstruct:
        case Op::OpCompositeExtract:
        case Op::OpCompositeInsert:
        case Op::OpVectorShuffle:
        case Op::OpCopyObject: return true;
        case Op::OpFMul:
        case Op::OpVectorTimesScalar:
        case Op::OpMatrixTimesScalar:
        case Op::OpMatrixTimesVector:
        case Op::OpVectorTimesMatrix:
        case Op::OpDot: return !varies(0) || !varies(1);
        case Op::OpFDiv: return !varies(1);
        case Op::OpSelect: return !varies(0);
        case Op::OpExtInst: {
            if (inst.operandWord(1) == GLSLstd450Fma) return !varies(2) || !varies(3);
            const FunctionFacts* f = facts(inst.operandWord(1));
            return f != nullptr && f->affine;
        }
        default: return false;
    }
}

// Whether reading one value twice here needs no normal for it: x x, fma(x, x, c) and dot(v, v)
// are squares, exact with the residual in the variance; a vector of one value (vec3(w), a
// colour's grey) is read componentwise, mostly, and would take a normal for nothing.
bool readsTwiceAsOne(const ir::Instruction& inst) {
    return inst.opcode == Op::OpFMul || inst.opcode == Op::OpDot ||
           inst.opcode == Op::OpCompositeConstruct ||
           (inst.opcode == Op::OpExtInst && inst.operandWord(1) == GLSLstd450Fma);
}

Carried merged(const Carried& a, const Carried& b) {
    Carried out;
    std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
    if (out.size() > kLongest) out.erase(out.begin(), out.end() - kLongest);
    return out;
}

// Whether `inst` is smooth in its varying operands, so that its rule's slopes pass their
// residuals on to its result as they pass their inputs' normals: products and quotients, and
// the functions without kinks or jumps. Through abs, min, max, floor, step and the like the
// slope is a poor account of the dependence, and a residual is taken no further.
bool smooth(const ir::Instruction& inst, FunctionFactsOf facts) {
    switch (inst.opcode) {
        case Op::OpFMul:
        case Op::OpFDiv:
        case Op::OpDot:
        case Op::OpVectorTimesScalar:
        case Op::OpMatrixTimesScalar:
        case Op::OpMatrixTimesVector:
        case Op::OpVectorTimesMatrix: return true;
        case Op::OpExtInst: {
            const FunctionFacts* f = facts(inst.operandWord(1));
            return f != nullptr && f->smooth;
        }
        default: return false;
    }
}

// The residuals each value carries, and how often each is shared, along one kind of path: through
// affine instructions only, or through smooth ones too.
struct Paths {
    bool throughSmooth;
    std::unordered_map<Id, Carried> carried;
    std::map<unsigned, unsigned> shares;  // an origin's index -> instructions shared at
};

// Counts where `inst`'s operands share a residual along `paths`, and what its result carries;
// `origin` is the residual it adds itself, if any.
void follow(Paths& paths, const ir::Instruction& inst, bool isAffine, bool isSmooth,
            std::optional<unsigned> origin) {
    std::vector<const Carried*> operands;
    std::set<unsigned> sharedHere;
    for (const ir::Word& w : inst.operands) {
        const auto c = paths.carried.find(w.value);
        if (!w.isId || c == paths.carried.end() || c->second.empty()) continue;
        if (std::find(operands.begin(), operands.end(), &c->second) == operands.end())
            operands.push_back(&c->second);
        else if (!readsTwiceAsOne(inst))  // one value read twice: min(b, b), b / b
            sharedHere.insert(c->second.begin(), c->second.end());
    }
    Carried all;
    for (std::size_t i = 0; i < operands.size(); ++i) {
        for (std::size_t j = i + 1; j < operands.size(); ++j)
            std::set_intersection(operands[i]->begin(), operands[i]->end(), operands[j]->begin(),
                                  operands[j]->end(), std::inserter(sharedHere, sharedHere.end()));
        all = merged(all, *operands[i]);
    }
    for (const unsigned s : sharedHere) ++paths.shares[s];
    const bool passesOn = isAffine || (paths.throughSmooth && isSmooth);
    if (origin) all = passesOn ? merged(all, {*origin}) : Carried{*origin};
    if (passesOn || origin) paths.carried[inst.result] = std::move(all);
}

// The residual a nonlinear instruction adds, named so that two instructions that add the same
// one share its name: x y and fma(x, y, c) for a deterministic c (spirv-opt fuses x * x + c
// into an fma, one per c) are the product of x and y; any other is its own.
using Origin = std::pair<Id, Id>;  // {x, y} of a product, x <= y; {result, 0} of any other
Origin originOf(const ir::Instruction& inst, const std::unordered_set<Id>& varying) {
    const auto varies = [&](std::size_t i) { return varying.count(inst.operandWord(i)) != 0; };
    const auto product = [&](std::size_t i) {
        const Id x = inst.operandWord(i);
        const Id y = inst.operandWord(i + 1);
        return Origin{std::min(x, y), std::max(x, y)};
    };
    if (inst.opcode == Op::OpFMul && varies(0) && varies(1)) return product(0);
    if (inst.opcode == Op::OpExtInst && inst.operandWord(1) == GLSLstd450Fma && varies(2) &&
        varies(3) && !varies(4))
        return product(2);
    return {inst.result, 0};
}

}  // namespace

std::unordered_map<Id, unsigned> sharedResiduals(const ir::Module& module,
                                                 const ir::Function& function,
                                                 const std::unordered_set<Id>& varying,
                                                 unsigned most, FunctionFactsOf facts) {
    std::unordered_set<Id> scalarFloats;
    for (const ir::Instruction& g : module.section(ir::Section::Global))
        if (g.opcode == Op::OpTypeFloat && g.operandWord(0) == 32) scalarFloats.insert(g.result);
    std::map<Origin, unsigned> origins;            // -> its index, in the order of the body
    std::unordered_map<Id, unsigned> originIndex;  // a nonlinear value -> its origin's
    Paths affinePaths{false, {}, {}};
    Paths smoothPaths{true, {}, {}};
    for (const ir::Block& block : function.blocks)
        for (const ir::Instruction& inst : block.body) {
            // A load reads a smoothed input: its value is affine in the inputs' normals, with
            // no residual.
            if (inst.result == 0 || varying.count(inst.result) == 0 || inst.opcode == Op::OpLoad)
                continue;
            const bool isAffine = affine(inst, varying, facts);
            const bool isSmooth = smooth(inst, facts);
            std::optional<unsigned> origin;
            if (!isAffine && scalarFloats.count(inst.type) != 0) {
                origin =
                    origins.emplace(originOf(inst, varying), static_cast<unsigned>(origins.size()))
                        .first->second;
                originIndex[inst.result] = *origin;
            }
            follow(affinePaths, inst, isAffine, isSmooth, origin);
            follow(smoothPaths, inst, isAffine, isSmooth, origin);
        }
    // Those shared along affine paths first, by how often; then those shared only through smooth
    // instructions (docs/correlation.md, "Shared residuals").
    std::vector<std::pair<unsigned, unsigned>> ranked(affinePaths.shares.begin(),
                                                      affinePaths.shares.end());
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    std::vector<std::pair<unsigned, unsigned>> smoothOnly;
    for (const auto& share : smoothPaths.shares)
        if (affinePaths.shares.count(share.first) == 0) smoothOnly.push_back(share);
    std::stable_sort(smoothOnly.begin(), smoothOnly.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    ranked.insert(ranked.end(), smoothOnly.begin(), smoothOnly.end());
    if (ranked.size() > most) ranked.resize(most);
    std::sort(ranked.begin(), ranked.end());
    std::map<unsigned, unsigned> normalOf;  // a chosen origin -> its normal, 0 to most - 1
    for (const auto& [origin, count] : ranked)
        normalOf.emplace(origin, static_cast<unsigned>(normalOf.size()));
    std::unordered_map<Id, unsigned> chosen;
    for (const auto& [value, origin] : originIndex) {
        const auto normal = normalOf.find(origin);
        if (normal != normalOf.end()) chosen.emplace(value, normal->second);
    }
    return chosen;
}

}  // namespace blc::analysis
