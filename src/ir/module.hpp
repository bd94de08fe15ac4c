// The in-memory SPIR-V module: sections in logical-layout order, functions as lists of blocks.
// Instructions keep their operand words with a per-word "is an id" flag, so that passes can
// rewrite ids without knowing every opcode's grammar (the reader takes it from spvBinaryParse).
#pragma once

#ifndef SPV_ENABLE_UTILITY_CODE
#define SPV_ENABLE_UTILITY_CODE  // spv::HasResultAndType
#endif
#include <spirv/unified1/spirv.hpp11>

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

namespace blc::ir {

using Id = std::uint32_t;

struct Word {
    std::uint32_t value = 0;
    bool isId = false;
};

inline Word id(Id v) { return {v, true}; }
inline Word literal(std::uint32_t v) { return {v, false}; }

// Source position from OpLine; file is the id of an OpString (0: no position).
struct SourceLoc {
    Id file = 0;
    std::uint32_t line = 0;
    std::uint32_t column = 0;

    bool valid() const { return file != 0; }
    bool operator==(const SourceLoc&) const = default;
};

struct Instruction {
    spv::Op opcode = spv::Op::OpNop;
    Id type = 0;    // result type id, 0 if none
    Id result = 0;  // result id, 0 if none
    std::vector<Word> operands;
    SourceLoc loc;
    // An OpLine stood right before this instruction in the binary it was read from; the writer
    // emits it again even where the position did not change, so that round trips are exact.
    bool explicitLine = false;

    std::uint32_t operandWord(std::size_t i) const { return operands.at(i).value; }
    void forEachIdOperand(const std::function<void(Id&)>& fn);
    void forEachIdOperand(const std::function<void(Id)>& fn) const;
};

struct Block {
    Instruction label;
    std::vector<Instruction> body;  // OpPhi first, merge instruction and terminator last

    Id id() const { return label.result; }
    const Instruction& terminator() const { return body.back(); }
    Instruction& terminator() { return body.back(); }
};

struct Function {
    Instruction def;  // OpFunction
    std::vector<Instruction> params;
    std::vector<Block> blocks;
    Instruction end;  // OpFunctionEnd

    Id id() const { return def.result; }
};

// The sections of SPIR-V's logical layout that precede the functions.
enum class Section : std::size_t {
    Capability,
    Extension,
    ExtInstImport,
    MemoryModel,
    EntryPoint,
    ExecutionMode,
    DebugSource,  // OpString, OpSource, OpSourceExtension, OpSourceContinued
    DebugName,    // OpName, OpMemberName
    ModuleProcessed,
    Annotation,
    Global,  // types, constants, global variables, OpUndef (interleaved as the layout allows)
};
constexpr std::size_t kSectionCount = static_cast<std::size_t>(Section::Global) + 1;

struct Module {
    std::uint32_t version = 0x00010000;
    std::uint32_t generator = 0;
    std::uint32_t bound = 1;
    std::array<std::vector<Instruction>, kSectionCount> sections;
    std::vector<Function> functions;

    std::vector<Instruction>& section(Section s) { return sections[static_cast<std::size_t>(s)]; }
    const std::vector<Instruction>& section(Section s) const {
        return sections[static_cast<std::size_t>(s)];
    }

    Id freshId() { return bound++; }

    // Visits every instruction in layout order (sections, then each function's parts).
    void forEachInstruction(const std::function<void(Instruction&)>& fn);
    void forEachInstruction(const std::function<void(const Instruction&)>& fn) const;

    Function* findFunction(Id id);
    // The OpName given to an id, or "" if none.
    std::string nameOf(Id id) const;
    // The text of the OpString with this id, or "" if none.
    std::string stringOf(Id id) const;
};

// Literal strings as SPIR-V packs them: UTF-8, NUL-terminated, padded to whole words.
std::vector<Word> encodeString(const std::string& s);
std::string decodeString(const std::vector<Word>& words, std::size_t first = 0);

// The section an opcode belongs to when it appears outside a function.
Section sectionOf(spv::Op opcode);

bool isBlockTerminator(spv::Op opcode);

// Whether a copy of an instruction with this opcode computes what the original does, anywhere
// in a straight-line block: no memory, no calls, no control flow.
bool computesOnly(spv::Op opcode);

// The decorations of an id (NoContraction under --exact) given to another, a copy of its
// instruction; the module's decorations are read on the first copy.
class DecorationCopier {
public:
    explicit DecorationCopier(Module& module) : module_(module) {}
    void copy(Id original, Id copy);

private:
    Module& module_;
    std::unordered_multimap<Id, Instruction> byTarget_;
    bool read_ = false;
};

}  // namespace blc::ir
