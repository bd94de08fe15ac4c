#include "ir/binary.hpp"

namespace blc::ir {
namespace {

constexpr std::uint32_t kMagic = 0x07230203;

class Writer {
public:
    std::vector<std::uint32_t> words;

    void emit(const Instruction& inst) {
        if (inst.loc.valid() && (inst.explicitLine || !(inst.loc == current_))) {
            words.push_back(opWord(spv::Op::OpLine, 4));
            words.insert(words.end(), {inst.loc.file, inst.loc.line, inst.loc.column});
        } else if (!inst.loc.valid() && current_.valid()) {
            words.push_back(opWord(spv::Op::OpNoLine, 1));
        }
        current_ = inst.loc;
        const std::size_t start = words.size();
        words.push_back(0);
        if (inst.type != 0) words.push_back(inst.type);
        if (inst.result != 0) words.push_back(inst.result);
        for (const Word& w : inst.operands) words.push_back(w.value);
        words[start] = opWord(inst.opcode, static_cast<std::uint32_t>(words.size() - start));
        if (isBlockTerminator(inst.opcode) || inst.opcode == spv::Op::OpFunctionEnd) current_ = {};
    }

private:
    static std::uint32_t opWord(spv::Op op, std::uint32_t count) {
        return (count << 16) | static_cast<std::uint32_t>(op);
    }
    SourceLoc current_;
};

}  // namespace

std::vector<std::uint32_t> writeModule(const Module& module) {
    Writer w;
    w.words = {kMagic, module.version, module.generator, module.bound, 0};
    for (const auto& section : module.sections)
        for (const Instruction& inst : section) w.emit(inst);
    for (const Function& f : module.functions) {
        w.emit(f.def);
        for (const Instruction& p : f.params) w.emit(p);
        for (const Block& b : f.blocks) {
            w.emit(b.label);
            for (const Instruction& inst : b.body) w.emit(inst);
        }
        w.emit(f.end);
    }
    return w.words;
}

}  // namespace blc::ir
