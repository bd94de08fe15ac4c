#include "codegen/export_function.hpp"

#include "codegen/kernel_layout.hpp"
#include "frontend/normalize/step.hpp"
#include "ir/builder.hpp"
#include "ir/kernel_abi.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

namespace blc::codegen {
namespace {

using ir::Id;
using spv::Op;

class Exporter {
public:
    Exporter(ir::Module& module, const CompileOptions& options, const EntrySignature& entry)
        : module_(module), builder_(module), options_(options), entry_(entry) {}

    void run() {
        ir::Function* main = frontend::entryFunction(module_);
        if (main == nullptr) throw std::logic_error("no entry point");
        inputs_.insert(blockVariable(module_, ir::abi::kInputsBlock));
        for (std::size_t k = 0; k < entry_.smoothed.size(); ++k)
            inputs_.insert(blockVariable(module_, ir::abi::smoothedBlock(k)));
        inputs_.erase(0);  // blocks that the shader does not read
        results_ = blockVariable(module_, ir::abi::kResultsBlock);
        const bool bandlimited = isBandlimited(options_.kernel);

        // The parameters: each entry parameter's mean, each smoothed one's variance after it,
        // and the variance's out pointer last.
        const Id floatType = builder_.typeFloat(32);
        auto vectorOf = [&](unsigned n) {
            return n == 1 ? floatType : builder_.typeVector(floatType, n);
        };
        const unsigned m = entry_.resultComponents;
        const Id resultType = vectorOf(m);
        std::vector<Id> parameterTypes;
        std::vector<unsigned> components;
        std::vector<std::size_t> meanParameter;  // entry parameter -> function parameter
        for (std::size_t p = 0; p < entry_.parameterComponents.size(); ++p) {
            meanParameter.push_back(components.size());
            components.push_back(entry_.parameterComponents[p]);
            if (bandlimited && isSmoothed(entry_, p))
                components.push_back(entry_.parameterComponents[p]);
        }
        for (const unsigned n : components) parameterTypes.push_back(vectorOf(n));
        const bool outVariance = bandlimited && options_.outputVariance;
        if (outVariance)
            parameterTypes.push_back(builder_.typePointer(spv::StorageClass::Function, resultType));
        std::vector<ir::Word> signature = {ir::id(resultType)};
        for (const Id t : parameterTypes) signature.push_back(ir::id(t));
        const Id functionType = builder_.unique(Op::OpTypeFunction, 0, signature);

        main->def.type = resultType;
        main->def.operands = {ir::literal(0), ir::id(functionType)};
        main->params.clear();
        for (const Id t : parameterTypes)
            main->params.push_back(builder_.make(Op::OpFunctionParameter, t, {}));

        // The float at index k of binding 0 (the kernel's layout: the parameters' means, then
        // the smoothed ones' variances), as a component of a parameter, extracted on entry.
        std::vector<std::pair<std::size_t, unsigned>> slots;  // index -> (parameter, component)
        for (std::size_t p = 0; p < entry_.parameterComponents.size(); ++p)
            for (unsigned c = 0; c < entry_.parameterComponents[p]; ++c)
                slots.push_back({meanParameter[p], c});
        if (bandlimited)
            for (const std::size_t p : entry_.smoothed)
                for (unsigned c = 0; c < entry_.parameterComponents[p]; ++c)
                    slots.push_back({meanParameter[p] + 1, c});
        std::vector<ir::Instruction> prologue;
        std::map<std::size_t, Id> extracted;
        auto slotValue = [&](std::size_t index) {
            if (index >= slots.size()) throw std::logic_error("an input index past the point");
            if (const auto known = extracted.find(index); known != extracted.end())
                return known->second;
            const auto [param, c] = slots[index];
            const Id value = main->params[param].result;
            if (components[param] == 1) return extracted[index] = value;
            ir::Instruction extract =
                builder_.make(Op::OpCompositeExtract, floatType, {ir::id(value), ir::literal(c)});
            prologue.push_back(extract);
            return extracted[index] = extract.result;
        };

        for (const ir::Block& block : main->blocks)
            for (const ir::Instruction& inst : block.body)
                if (inst.opcode == Op::OpIAdd || inst.opcode == Op::OpIMul ||
                    inst.opcode == Op::OpCopyObject || inst.opcode == Op::OpBitcast)
                    integers_[inst.result] = inst;
        std::map<Id, Id> replaced;         // loads of binding 0 -> parameter components
        std::map<Id, std::size_t> chains;  // access chains into binding 0 or 1 -> index
        std::vector<Id> stored(bandlimited ? 2 * m : m, 0);
        for (ir::Block& block : main->blocks) {
            std::vector<ir::Instruction> body;
            for (ir::Instruction& inst : block.body) {
                if (inst.opcode == Op::OpAccessChain &&
                    (inputs_.count(inst.operandWord(0)) != 0 || inst.operandWord(0) == results_)) {
                    chains[inst.result] = constantIndex(inst.operands.back().value);
                    continue;
                }
                if (inst.opcode == Op::OpLoad && chains.count(inst.operandWord(0)) != 0) {
                    replaced[inst.result] = slotValue(chains.at(inst.operandWord(0)));
                    continue;
                }
                if (inst.opcode == Op::OpStore && chains.count(inst.operandWord(0)) != 0) {
                    stored.at(chains.at(inst.operandWord(0))) = inst.operandWord(1);
                    continue;
                }
                if (inst.opcode == Op::OpReturn) {
                    auto value = [&](std::size_t first) {
                        if (m == 1) return stored[first];
                        std::vector<ir::Word> parts;
                        for (unsigned c = 0; c < m; ++c) parts.push_back(ir::id(stored[first + c]));
                        ir::Instruction construct =
                            builder_.make(Op::OpCompositeConstruct, resultType, parts, inst.loc);
                        body.push_back(construct);
                        return construct.result;
                    };
                    if (outVariance)
                        body.push_back(builder_.make(
                            Op::OpStore, 0, {ir::id(main->params.back().result), ir::id(value(m))},
                            inst.loc));
                    body.push_back(
                        builder_.make(Op::OpReturnValue, 0, {ir::id(value(0))}, inst.loc));
                    continue;
                }
                body.push_back(std::move(inst));
            }
            block.body = std::move(body);
        }
        for (const Id s : std::vector<Id>(stored.begin(), stored.begin() + m))
            if (s == 0) throw std::logic_error("a result component is never stored");
        // The prologue after the entry block's variables.
        std::vector<ir::Instruction>& first = main->blocks.front().body;
        auto at = first.begin();
        while (at != first.end() && at->opcode == Op::OpVariable) ++at;
        first.insert(at, prologue.begin(), prologue.end());
        for (ir::Block& block : main->blocks)
            for (ir::Instruction& inst : block.body)
                inst.forEachIdOperand([&](Id& id) {
                    if (const auto r = replaced.find(id); r != replaced.end()) id = r->second;
                });
        finishModule(main->def.result);
    }

private:
    // The value of an index that folds to a constant (the single point's buffer index).
    std::size_t constantIndex(Id id) {
        if (const ir::Instruction* g = builder_.findGlobal(id)) {
            if (g->opcode != Op::OpConstant) throw std::logic_error("a non-constant index");
            return g->operandWord(0);
        }
        const auto def = integers_.find(id);
        if (def == integers_.end()) throw std::logic_error("an index that is not constant");
        const ir::Instruction& i = def->second;
        if (i.opcode == Op::OpIAdd)
            return constantIndex(i.operandWord(0)) + constantIndex(i.operandWord(1));
        if (i.opcode == Op::OpIMul)
            return constantIndex(i.operandWord(0)) * constantIndex(i.operandWord(1));
        return constantIndex(i.operandWord(0));  // a copy
    }

    // No entry point, the buffers gone, the function exported under its name.
    void finishModule(Id function) {
        const std::string name = exportedName(entry_, options_.kernel);
        module_.section(ir::Section::EntryPoint).clear();
        module_.section(ir::Section::ExecutionMode).clear();
        std::set<Id> removed(inputs_.begin(), inputs_.end());
        removed.insert(results_);
        std::erase_if(module_.section(ir::Section::Global), [&](const ir::Instruction& g) {
            return g.opcode == Op::OpVariable && removed.count(g.result) != 0;
        });
        for (const ir::Section s : {ir::Section::Annotation, ir::Section::DebugName})
            std::erase_if(module_.section(s), [&](const ir::Instruction& i) {
                return !i.operands.empty() &&
                       (removed.count(i.operandWord(0)) != 0 || i.operandWord(0) == function);
            });
        ir::Instruction capability;
        capability.opcode = Op::OpCapability;
        capability.operands = {ir::literal(static_cast<std::uint32_t>(spv::Capability::Linkage))};
        module_.section(ir::Section::Capability).push_back(capability);
        ir::Instruction debugName;
        debugName.opcode = Op::OpName;
        debugName.operands = ir::encodeString(name);
        debugName.operands.insert(debugName.operands.begin(), ir::id(function));
        module_.section(ir::Section::DebugName).push_back(std::move(debugName));
        ir::Instruction linkage;
        linkage.opcode = Op::OpDecorate;
        linkage.operands = {
            ir::id(function),
            ir::literal(static_cast<std::uint32_t>(spv::Decoration::LinkageAttributes))};
        for (const ir::Word& w : ir::encodeString(name)) linkage.operands.push_back(w);
        linkage.operands.push_back(
            ir::literal(static_cast<std::uint32_t>(spv::LinkageType::Export)));
        module_.section(ir::Section::Annotation).push_back(std::move(linkage));
    }

    ir::Module& module_;
    ir::Builder builder_;
    const CompileOptions& options_;
    const EntrySignature& entry_;
    std::set<Id> inputs_;
    std::map<Id, ir::Instruction> integers_;  // the arithmetic that buffer indices are made of
    Id results_ = 0;
};

}  // namespace

std::string exportedName(const EntrySignature& entry, Kernel kernel) {
    return entry.name + (isBandlimited(kernel) ? "_bl" : "");
}

bool isSmoothed(const EntrySignature& entry, std::size_t p) {
    return std::ranges::find(entry.smoothed, p) != entry.smoothed.end();
}

Status exportFunction(ir::Module& module, const CompileOptions& options,
                      const EntrySignature& entry, const DiagnosticConsumer& sink) {
    try {
        Exporter(module, options, entry).run();
        return Status::Ok;
    } catch (const std::logic_error& bug) {
        sink({Severity::Error, "", 0, 0, std::string("exporting the function: ") + bug.what()});
        return Status::Internal;
    }
}

}  // namespace blc::codegen
