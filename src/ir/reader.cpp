#include "ir/binary.hpp"

#include <spirv-tools/libspirv.h>

#include <memory>

namespace blc::ir {
namespace {

bool isIdOperand(spv_operand_type_t type) {
    switch (type) {
        case SPV_OPERAND_TYPE_ID:
        case SPV_OPERAND_TYPE_TYPE_ID:
        case SPV_OPERAND_TYPE_RESULT_ID:
        case SPV_OPERAND_TYPE_MEMORY_SEMANTICS_ID:
        case SPV_OPERAND_TYPE_SCOPE_ID: return true;
        default: return false;
    }
}

// Builds the module while spvBinaryParse walks the binary.
class ModuleBuilder {
public:
    Module module;
    std::string error;

    void header(std::uint32_t version, std::uint32_t generator, std::uint32_t bound) {
        module.version = version;
        module.generator = generator;
        module.bound = bound;
    }

    void instruction(const spv_parsed_instruction_t& parsed) {
        const auto opcode = static_cast<spv::Op>(parsed.opcode);
        if (opcode == spv::Op::OpLine) {
            loc_ = {parsed.words[1], parsed.words[2], parsed.words[3]};
            pendingLine_ = true;
            return;
        }
        if (opcode == spv::Op::OpNoLine) {
            loc_ = {};
            pendingLine_ = false;
            return;
        }
        Instruction inst = convert(parsed, opcode);
        place(std::move(inst));
    }

    // After the last instruction: a function left open has no OpFunctionEnd to write back.
    void finish() {
        if (error.empty() && !functionClosed_) error = "a function without OpFunctionEnd";
    }

private:
    Instruction convert(const spv_parsed_instruction_t& parsed, spv::Op opcode) {
        Instruction inst;
        inst.opcode = opcode;
        inst.type = parsed.type_id;
        inst.result = parsed.result_id;
        inst.loc = loc_;
        inst.explicitLine = pendingLine_;
        pendingLine_ = false;
        for (std::uint16_t i = 0; i < parsed.num_operands; ++i) {
            const spv_parsed_operand_t& op = parsed.operands[i];
            if (op.type == SPV_OPERAND_TYPE_TYPE_ID && i == 0 && parsed.type_id != 0) continue;
            if (op.type == SPV_OPERAND_TYPE_RESULT_ID) continue;
            const bool idWord = isIdOperand(op.type);
            for (std::uint16_t w = 0; w < op.num_words; ++w)
                inst.operands.push_back({parsed.words[op.offset + w], idWord});
        }
        return inst;
    }

    void place(Instruction inst) {
        using spv::Op;
        const Op op = inst.opcode;
        if (op == Op::OpFunction) {
            module.functions.push_back({});
            module.functions.back().def = std::move(inst);
            functionClosed_ = false;
            return;
        }
        if (module.functions.empty() || functionClosed_) {
            if (op == Op::OpFunctionParameter || op == Op::OpLabel || op == Op::OpFunctionEnd) {
                error = "instruction outside a function";
                return;
            }
            module.section(sectionOf(op)).push_back(std::move(inst));
            return;
        }
        Function& f = module.functions.back();
        if (op == Op::OpFunctionParameter) {
            f.params.push_back(std::move(inst));
        } else if (op == Op::OpLabel) {
            f.blocks.push_back({});
            f.blocks.back().label = std::move(inst);
        } else if (op == Op::OpFunctionEnd) {
            f.end = std::move(inst);
            functionClosed_ = true;
            loc_ = {};
            return;
        } else if (f.blocks.empty()) {
            error = "instruction before the first block of a function";
            return;
        } else {
            const bool terminator = isBlockTerminator(op);
            f.blocks.back().body.push_back(std::move(inst));
            if (terminator) loc_ = {};  // an OpLine's scope ends with its block
        }
    }

    SourceLoc loc_;
    bool pendingLine_ = false;
    bool functionClosed_ = true;
};

}  // namespace

ReadResult readModule(const std::vector<std::uint32_t>& words) {
    ModuleBuilder builder;
    std::unique_ptr<spv_context_t, void (*)(spv_context)> context(
        spvContextCreate(SPV_ENV_UNIVERSAL_1_6), spvContextDestroy);
    spv_diagnostic diagnostic = nullptr;
    auto onHeader = [](void* user, spv_endianness_t, std::uint32_t, std::uint32_t version,
                       std::uint32_t generator, std::uint32_t bound,
                       std::uint32_t) -> spv_result_t {
        static_cast<ModuleBuilder*>(user)->header(version, generator, bound);
        return SPV_SUCCESS;
    };
    auto onInstruction = [](void* user, const spv_parsed_instruction_t* parsed) -> spv_result_t {
        auto* b = static_cast<ModuleBuilder*>(user);
        b->instruction(*parsed);
        return b->error.empty() ? SPV_SUCCESS : SPV_ERROR_INVALID_BINARY;
    };
    const spv_result_t rc = spvBinaryParse(context.get(), &builder, words.data(), words.size(),
                                           onHeader, onInstruction, &diagnostic);
    if (rc == SPV_SUCCESS) builder.finish();
    ReadResult result;
    if (rc != SPV_SUCCESS || !builder.error.empty()) {
        result.error =
            builder.error.empty() && diagnostic != nullptr ? diagnostic->error : builder.error;
        if (result.error.empty()) result.error = "not a SPIR-V binary";
    } else {
        result.module = std::move(builder.module);
    }
    spvDiagnosticDestroy(diagnostic);
    return result;
}

}  // namespace blc::ir
