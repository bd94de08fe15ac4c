#include "ir/module.hpp"

namespace blc::ir {

void Instruction::forEachIdOperand(const std::function<void(Id&)>& fn) {
    if (type != 0) fn(type);
    for (Word& w : operands)
        if (w.isId) fn(w.value);
}

void Instruction::forEachIdOperand(const std::function<void(Id)>& fn) const {
    if (type != 0) fn(type);
    for (const Word& w : operands)
        if (w.isId) fn(w.value);
}

void Module::forEachInstruction(const std::function<void(Instruction&)>& fn) {
    for (auto& section : sections)
        for (Instruction& inst : section) fn(inst);
    for (Function& f : functions) {
        fn(f.def);
        for (Instruction& p : f.params) fn(p);
        for (Block& b : f.blocks) {
            fn(b.label);
            for (Instruction& inst : b.body) fn(inst);
        }
        fn(f.end);
    }
}

void Module::forEachInstruction(const std::function<void(const Instruction&)>& fn) const {
    const_cast<Module*>(this)->forEachInstruction([&](Instruction& i) { fn(i); });
}

Function* Module::findFunction(Id fid) {
    for (Function& f : functions)
        if (f.id() == fid) return &f;
    return nullptr;
}

std::string Module::nameOf(Id target) const {
    for (const Instruction& inst : section(Section::DebugName))
        if (inst.opcode == spv::Op::OpName && inst.operandWord(0) == target)
            return decodeString(inst.operands, 1);
    return "";
}

std::string Module::stringOf(Id sid) const {
    for (const Instruction& inst : section(Section::DebugSource))
        if (inst.opcode == spv::Op::OpString && inst.result == sid)
            return decodeString(inst.operands, 0);
    return "";
}

std::vector<Word> encodeString(const std::string& s) {
    std::vector<Word> words((s.size() + 4) / 4);
    for (std::size_t i = 0; i < s.size(); ++i)
        words[i / 4].value |= static_cast<std::uint32_t>(static_cast<unsigned char>(s[i]))
                              << (8 * (i % 4));
    return words;
}

std::string decodeString(const std::vector<Word>& words, std::size_t first) {
    std::string s;
    for (std::size_t w = first; w < words.size(); ++w)
        for (int b = 0; b < 4; ++b) {
            const char c = static_cast<char>((words[w].value >> (8 * b)) & 0xffu);
            if (c == '\0') return s;
            s.push_back(c);
        }
    return s;
}

Section sectionOf(spv::Op opcode) {
    using spv::Op;
    switch (opcode) {
        case Op::OpCapability: return Section::Capability;
        case Op::OpExtension: return Section::Extension;
        case Op::OpExtInstImport: return Section::ExtInstImport;
        case Op::OpMemoryModel: return Section::MemoryModel;
        case Op::OpEntryPoint: return Section::EntryPoint;
        case Op::OpExecutionMode:
        case Op::OpExecutionModeId: return Section::ExecutionMode;
        case Op::OpString:
        case Op::OpSource:
        case Op::OpSourceExtension:
        case Op::OpSourceContinued: return Section::DebugSource;
        case Op::OpName:
        case Op::OpMemberName: return Section::DebugName;
        case Op::OpModuleProcessed: return Section::ModuleProcessed;
        case Op::OpDecorate:
        case Op::OpMemberDecorate:
        case Op::OpDecorationGroup:
        case Op::OpGroupDecorate:
        case Op::OpGroupMemberDecorate:
        case Op::OpDecorateId:
        case Op::OpDecorateString:
        case Op::OpMemberDecorateString: return Section::Annotation;
        default: return Section::Global;
    }
}

bool computesOnly(spv::Op opcode) {
    using spv::Op;
    switch (opcode) {
        case Op::OpLoad:
        case Op::OpStore:
        case Op::OpAccessChain:
        case Op::OpInBoundsAccessChain:
        case Op::OpVariable:
        case Op::OpFunctionCall:
        case Op::OpPhi:
        case Op::OpCopyMemory: return false;
        default: return !isBlockTerminator(opcode);
    }
}

void DecorationCopier::copy(Id original, Id copy) {
    std::vector<Instruction>& annotations = module_.section(Section::Annotation);
    if (!read_) {
        for (const Instruction& a : annotations)
            if (a.opcode == spv::Op::OpDecorate) byTarget_.emplace(a.operandWord(0), a);
        read_ = true;
    }
    const auto [first, last] = byTarget_.equal_range(original);
    for (auto d = first; d != last; ++d) {
        Instruction decoration = d->second;
        decoration.operands[0].value = copy;
        annotations.push_back(std::move(decoration));
    }
}

bool isBlockTerminator(spv::Op opcode) {
    using spv::Op;
    switch (opcode) {
        case Op::OpBranch:
        case Op::OpBranchConditional:
        case Op::OpSwitch:
        case Op::OpReturn:
        case Op::OpReturnValue:
        case Op::OpKill:
        case Op::OpUnreachable:
        case Op::OpTerminateInvocation: return true;
        default: return false;
    }
}

}  // namespace blc::ir
