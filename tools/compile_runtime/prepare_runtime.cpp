#include "prepare_runtime.hpp"

#include "ir/binary.hpp"
#include "ir/builder.hpp"

#include <spirv-tools/optimizer.hpp>

#include <initializer_list>
#include <optional>
#include <set>

namespace blc::runtime {
namespace {

using ir::Id;
using spv::Op;

bool isEntryPoint(const ir::Module& module, Id function) {
    for (const ir::Instruction& e : module.section(ir::Section::EntryPoint))
        if (e.operandWord(1) == function) return true;
    return false;
}

// glslang passes parameters by pointer, and a function that assigns to one stores through it.
// Such a parameter is copied into a local first, so that the parameter itself is only loaded
// (the inliner then reads the caller's value directly) and the local is promoted like any other.
void copyAssignedParameters(ir::Module& module, ir::Function& function) {
    ir::Builder builder(module);
    std::vector<ir::Instruction> copies;  // loads and stores after the entry block's variables
    std::vector<ir::Instruction> locals;
    for (const ir::Instruction& param : function.params) {
        bool onlyLoaded = true;
        for (const ir::Block& b : function.blocks)
            for (const ir::Instruction& inst : b.body)
                inst.forEachIdOperand([&](Id used) {
                    if (used != param.result) return;
                    if (inst.opcode != Op::OpLoad || inst.operandWord(0) != param.result)
                        onlyLoaded = false;
                });
        if (onlyLoaded) continue;
        const ir::Instruction* pointer = builder.findGlobal(param.type);
        const Id pointee = pointer->operandWord(1);
        locals.push_back(
            builder.make(Op::OpVariable, param.type,
                         {ir::literal(static_cast<std::uint32_t>(spv::StorageClass::Function))}));
        const Id local = locals.back().result;
        for (ir::Block& b : function.blocks)
            for (ir::Instruction& inst : b.body)
                inst.forEachIdOperand([&](Id& used) {
                    if (used == param.result) used = local;
                });
        ir::Instruction load = builder.make(Op::OpLoad, pointee, {ir::id(param.result)});
        copies.push_back(builder.make(Op::OpStore, 0, {ir::id(local), ir::id(load.result)}));
        copies.insert(copies.end() - 1, std::move(load));
    }
    std::vector<ir::Instruction>& entry = function.blocks.front().body;
    auto firstNonVariable = entry.begin();
    while (firstNonVariable->opcode == Op::OpVariable) ++firstNonVariable;
    const auto afterVariables = entry.insert(firstNonVariable, copies.begin(), copies.end());
    entry.insert(afterVariables, locals.begin(), locals.end());
}

ir::Instruction exportDecoration(Id function) {
    ir::Instruction decorate;
    decorate.opcode = Op::OpDecorate;
    decorate.operands = {
        ir::id(function),
        ir::literal(static_cast<std::uint32_t>(spv::Decoration::LinkageAttributes))};
    for (const ir::Word w : ir::encodeString("blc_runtime_" + std::to_string(function)))
        decorate.operands.push_back(w);
    decorate.operands.push_back(ir::literal(static_cast<std::uint32_t>(spv::LinkageType::Export)));
    return decorate;
}

ir::Instruction capability(spv::Capability c) {
    ir::Instruction inst;
    inst.opcode = Op::OpCapability;
    inst.operands = {ir::literal(static_cast<std::uint32_t>(c))};
    return inst;
}

// What the inliner relies on, or "" when every function but the entry point has it.
std::string checkPrepared(const ir::Module& module) {
    for (const ir::Function& f : module.functions) {
        if (isEntryPoint(module, f.id())) continue;
        const std::string name = module.nameOf(f.id());
        std::set<Id> params;
        for (const ir::Instruction& p : f.params) params.insert(p.result);
        unsigned returns = 0;
        for (const ir::Block& b : f.blocks)
            for (const ir::Instruction& inst : b.body) {
                if (inst.opcode == Op::OpFunctionCall) return name + " still calls a function";
                if (inst.opcode == Op::OpReturn || inst.opcode == Op::OpReturnValue) ++returns;
                bool misused = false;
                inst.forEachIdOperand([&](Id used) {
                    misused = misused || (params.contains(used) && inst.opcode != Op::OpLoad);
                });
                if (misused) return name + " uses a parameter other than by loading it";
            }
        if (returns != 1) return name + " has " + std::to_string(returns) + " returns";
    }
    return "";
}

// Runs spirv-opt's passes over *module; returns "" or spirv-opt's complaint.
std::string optimize(std::optional<ir::Module>* module, std::initializer_list<const char*> flags) {
    spvtools::Optimizer optimizer(SPV_ENV_UNIVERSAL_1_3);  // Vulkan has no Linkage
    std::string errors;
    optimizer.SetMessageConsumer(
        [&](spv_message_level_t level, const char*, const spv_position_t&, const char* text) {
            if (level <= SPV_MSG_ERROR) errors += std::string(text) + "\n";
        });
    for (const char* flag : flags) optimizer.RegisterPassFromFlag(flag);
    const std::vector<std::uint32_t> input = ir::writeModule(**module);
    std::vector<std::uint32_t> output;
    if (!optimizer.Run(input.data(), input.size(), &output))
        return "spirv-opt failed on the runtime: " + errors;
    ir::ReadResult read = ir::readModule(output);
    if (!read.module) return "spirv-opt's module does not read: " + read.error;
    *module = std::move(read.module);
    return "";
}

}  // namespace

std::string prepareForInlining(std::vector<std::uint32_t>* words) {
    ir::ReadResult read = ir::readModule(*words);
    if (!read.module) return "glslang's module does not read: " + read.error;
    std::optional<ir::Module> module = std::move(read.module);
    // spirv-opt transforms the functions reachable from an entry point or exported: the
    // runtime's functions are exported for the passes' sake, and the marks removed after.
    module->section(ir::Section::Capability).push_back(capability(spv::Capability::Linkage));
    for (const ir::Function& f : module->functions)
        if (!isEntryPoint(*module, f.id()))
            module->section(ir::Section::Annotation).push_back(exportDecoration(f.id()));
    std::string failed = optimize(&module, {"--merge-return", "--inline-entry-points-exhaustive"});
    // After inlining, so that a helper's inout parameter still writes to its caller's value.
    if (failed.empty()) {
        for (ir::Function& f : module->functions)
            if (!isEntryPoint(*module, f.id())) copyAssignedParameters(*module, f);
        failed =
            optimize(&module, {"--scalar-replacement=0", "--convert-local-access-chains",
                               "--eliminate-local-single-block", "--eliminate-local-single-store",
                               "--ssa-rewrite", "--eliminate-dead-code-aggressive"});
    }
    if (!failed.empty()) return failed;
    std::erase_if(module->section(ir::Section::Capability), [](const ir::Instruction& c) {
        return c.operandWord(0) == static_cast<std::uint32_t>(spv::Capability::Linkage);
    });
    std::erase_if(module->section(ir::Section::Annotation), [](const ir::Instruction& d) {
        return d.opcode == Op::OpDecorate &&
               d.operandWord(1) == static_cast<std::uint32_t>(spv::Decoration::LinkageAttributes);
    });
    if (failed = checkPrepared(*module); !failed.empty())
        return "the runtime is not ready for inlining: " + failed;
    *words = ir::writeModule(*module);
    return "";
}

}  // namespace blc::runtime
