// Creates instructions with fresh ids, and types and constants without duplicates.
#pragma once

#include "ir/module.hpp"

#include <initializer_list>
#include <vector>

namespace blc::ir {

class Builder {
public:
    explicit Builder(Module& module) : module_(module) {}

    Id freshId() { return module_.freshId(); }

    // An instruction with a fresh result id (or none for opcodes without a result).
    Instruction make(spv::Op opcode, Id type, std::vector<Word> operands, SourceLoc loc = {});

    Id typeVoid();
    Id typeBool();
    Id typeInt(std::uint32_t width, bool isSigned);
    Id typeFloat(std::uint32_t width);
    Id typeVector(Id component, std::uint32_t count);
    Id typePointer(spv::StorageClass storage, Id pointee);

    Id constantBool(bool value);
    Id constantUInt(std::uint32_t value);
    Id constantInt(std::int32_t value);
    Id constantFloat(float value);
    Id constantComposite(Id type, const std::vector<Id>& parts);
    // A scalar constant of any type from its literal words.
    Id constant(Id type, const std::vector<std::uint32_t>& literalWords);

    // The defining global instruction of an id, or nullptr.
    const Instruction* findGlobal(Id result) const;

    // Returns the result of an existing global instruction with the same opcode, type and
    // operands, or appends a new one.
    Id unique(spv::Op opcode, Id type, std::vector<Word> operands);

private:
    Module& module_;
};

}  // namespace blc::ir
