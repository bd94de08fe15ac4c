// Refusals that need no control-flow analysis: memory writes other than the shader's result,
// barriers and atomics (checked on glslang's module, where every position is still known),
// and calls that could not be inlined.
#include "frontend/normalize/step.hpp"

#include "ir/def_use.hpp"
#include "ir/kernel_abi.hpp"

#include <string>

namespace blc::frontend {
namespace {

using spv::Op;

bool isAtomic(Op op) {
    const auto v = static_cast<unsigned>(op);
    return (v >= static_cast<unsigned>(Op::OpAtomicLoad) &&
            v <= static_cast<unsigned>(Op::OpAtomicXor)) ||
           op == Op::OpAtomicFlagTestAndSet || op == Op::OpAtomicFlagClear ||
           op == Op::OpAtomicFMinEXT || op == Op::OpAtomicFMaxEXT || op == Op::OpAtomicFAddEXT;
}

// The variable a pointer is derived from through access chains, or nullptr.
const ir::Instruction* rootVariable(const ir::DefUse& du, ir::Id pointer) {
    const ir::Instruction* def = du.def(pointer);
    while (def != nullptr &&
           (def->opcode == Op::OpAccessChain || def->opcode == Op::OpInBoundsAccessChain ||
            def->opcode == Op::OpPtrAccessChain || def->opcode == Op::OpCopyObject))
        def = du.def(def->operandWord(0));
    return def != nullptr && def->opcode == Op::OpVariable ? def : nullptr;
}

// The OpName of the type a variable points to (a buffer's block type), or "".
std::string pointeeName(const ir::Module& module, const ir::DefUse& du,
                        const ir::Instruction& var) {
    const ir::Instruction* pointerType = du.def(var.type);
    return pointerType != nullptr ? module.nameOf(pointerType->operandWord(1)) : "";
}

class CheckUnsupported : public Step {
public:
    std::string name() const override { return "check-unsupported"; }

    Status run(ir::Module& module, NormalizeContext& context) override {
        ir::DefUse du(module);
        Status status = Status::Ok;
        auto refuse = [&](const ir::Instruction& inst, const std::string& message,
                          const std::string& token = "") {
            reportAt(module, inst.loc, message, context, token);
            status = Status::Unsupported;
        };
        for (const ir::Function& f : module.functions)
            for (const ir::Block& b : f.blocks)
                for (const ir::Instruction& inst : b.body) {
                    if (inst.opcode == Op::OpControlBarrier || inst.opcode == Op::OpMemoryBarrier) {
                        refuse(inst,
                               "barriers are not supported: a band-limited shader is one "
                               "invocation's pure function; remove the barrier");
                    } else if (isAtomic(inst.opcode)) {
                        refuse(inst,
                               "atomic operations are not supported: a band-limited "
                               "shader may not write memory; compute the value instead");
                    } else if (inst.opcode == Op::OpImageWrite) {
                        refuse(inst,
                               "image writes are not supported: a band-limited shader "
                               "may only return its result");
                    } else if (inst.opcode == Op::OpStore || inst.opcode == Op::OpCopyMemory) {
                        const ir::Instruction* var = rootVariable(du, inst.operandWord(0));
                        if (var == nullptr) continue;
                        const auto storage = static_cast<spv::StorageClass>(var->operandWord(0));
                        if (storage == spv::StorageClass::Function ||
                            storage == spv::StorageClass::Private)
                            continue;
                        const std::string block = pointeeName(module, du, *var);
                        if (block == ir::abi::kResultsBlock) continue;
                        std::string name = module.nameOf(var->result);
                        if (name.empty()) name = block;  // an anonymous block instance
                        refuse(inst,
                               "writes to memory are not supported (here: " +
                                   (name.empty() ? std::string("a buffer") : "'" + name + "'") +
                                   "); a band-limited shader may only return its result, "
                                   "so return the value instead of storing it",
                               module.nameOf(var->result));
                    }
                }
        return status;
    }
};

class CheckCallsInlined : public Step {
public:
    std::string name() const override { return "check-calls-inlined"; }

    Status run(ir::Module& module, NormalizeContext& context) override {
        ir::Function* entry = entryFunction(module);
        Status status = Status::Ok;
        for (const ir::Block& b : entry->blocks)
            for (const ir::Instruction& inst : b.body)
                if (inst.opcode == Op::OpFunctionCall) {
                    std::string callee = module.nameOf(inst.operandWord(0));
                    callee = callee.substr(0, callee.find('('));
                    reportAt(module, inst.loc,
                             "the call to '" + callee +
                                 "' cannot be inlined; blc inlines every call, so the function "
                                 "must return from its end or from an if, not from inside a loop",
                             context, callee + "(");
                    status = Status::Unsupported;
                }
        return status;
    }
};

}  // namespace

std::unique_ptr<Step> makeCheckUnsupportedStep() { return std::make_unique<CheckUnsupported>(); }
std::unique_ptr<Step> makeCheckCallsInlinedStep() { return std::make_unique<CheckCallsInlined>(); }

}  // namespace blc::frontend
