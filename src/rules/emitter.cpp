#include "rules/emitter.hpp"

#include <algorithm>
#include <stdexcept>

namespace blc::rules {

using ir::Id;
using spv::Op;

Emitter::Emitter(ir::Module& module, RuntimeLinker& runtime)
    : module_(module), builder_(module), decorations_(module), runtime_(runtime) {
    for (const ir::Instruction& g : module.section(ir::Section::Global))
        if (g.result != 0 && g.type != 0) types_[g.result] = g.type;
    for (const ir::Instruction& import : module.section(ir::Section::ExtInstImport))
        if (ir::decodeString(import.operands) == "GLSL.std.450") glsl_ = import.result;
    if (glsl_ == 0) {
        ir::Instruction import;
        import.opcode = Op::OpExtInstImport;
        import.result = module.freshId();
        import.operands = ir::encodeString("GLSL.std.450");
        glsl_ = import.result;
        module.section(ir::Section::ExtInstImport).push_back(std::move(import));
    }
    for (const ir::Function& f : module.functions)
        for (const ir::Block& b : f.blocks)
            for (const ir::Instruction& i : b.body)
                if (i.result != 0 && i.type != 0) types_[i.result] = i.type;
}

Id Emitter::typeOf(Id value) const {
    const auto t = types_.find(value);
    if (t != types_.end()) return t->second;
    const ir::Instruction* global = builder_.findGlobal(value);  // a constant made since
    if (global == nullptr || global->type == 0)
        throw std::logic_error("no type for %" + std::to_string(value));
    return global->type;
}

Id Emitter::floatType() { return builder_.typeFloat(32); }

Id Emitter::floatVector(unsigned n) {
    return n == 1 ? floatType() : builder_.typeVector(floatType(), n);
}

unsigned Emitter::components(Id type) const {
    const ir::Instruction* t = builder_.findGlobal(type);
    return t != nullptr && t->opcode == Op::OpTypeVector ? t->operandWord(1) : 1;
}

Id Emitter::componentType(Id type) const {
    const ir::Instruction* t = builder_.findGlobal(type);
    return t != nullptr && t->opcode == Op::OpTypeVector ? t->operandWord(0) : type;
}

bool Emitter::isBoolType(Id type) const {
    const ir::Instruction* t = builder_.findGlobal(componentType(type));
    return t != nullptr && t->opcode == Op::OpTypeBool;
}

bool Emitter::isIntType(Id type) const {
    const ir::Instruction* t = builder_.findGlobal(componentType(type));
    return t != nullptr && t->opcode == Op::OpTypeInt;
}

bool Emitter::isSignedIntType(Id type) const {
    const ir::Instruction* t = builder_.findGlobal(componentType(type));
    return t != nullptr && t->opcode == Op::OpTypeInt && t->operandWord(1) == 1;
}

Id Emitter::asFloat(Id type) { return floatVector(components(type)); }

Id Emitter::asBool(Id type) {
    const unsigned n = components(type);
    return n == 1 ? builder_.typeBool() : builder_.typeVector(builder_.typeBool(), n);
}

Id Emitter::op(Op opcode, Id type, const std::vector<ir::Word>& operands) {
    ir::Instruction inst = builder_.make(opcode, type, operands, loc_);
    const Id result = inst.result;
    if (result != 0) types_[result] = type;
    body_.push_back(std::move(inst));
    return result;
}

Id Emitter::op(Op opcode, Id type, std::initializer_list<Id> operands) {
    std::vector<ir::Word> words;
    for (const Id o : operands) words.push_back(ir::id(o));
    return op(opcode, type, words);
}

Id Emitter::ext(GLSLstd450 instruction, Id type, std::initializer_list<Id> operands) {
    std::vector<ir::Word> words = {ir::id(glsl_), ir::literal(instruction)};
    for (const Id o : operands) words.push_back(ir::id(o));
    return op(Op::OpExtInst, type, words);
}

void Emitter::keep(const ir::Instruction& inst) {
    if (inst.result != 0 && inst.type != 0) types_[inst.result] = inst.type;  // a float twin's
    body_.push_back(inst);
}

Id Emitter::constant(Id type, float value) {
    const Id scalar = builder_.constantFloat(value);
    const unsigned n = components(type);
    if (n == 1) return scalar;
    return builder_.constantComposite(type, std::vector<Id>(n, scalar));
}

Id Emitter::add(Id a, Id b) {
    if (a == 0) return b;
    if (b == 0) return a;
    return op(Op::OpFAdd, typeOf(a), {a, b});
}

Id Emitter::sub(Id a, Id b) {
    if (b == 0) return a;
    if (a == 0) return op(Op::OpFNegate, typeOf(b), {b});
    return op(Op::OpFSub, typeOf(a), {a, b});
}

Id Emitter::mul(Id a, Id b) {
    if (a == 0 || b == 0) return 0;
    return op(Op::OpFMul, typeOf(a), {a, b});
}

Id Emitter::scale(Id a, float c) {
    if (a == 0) return 0;
    return op(Op::OpFMul, typeOf(a), {a, constant(typeOf(a), c)});
}

const ir::Instruction* Emitter::recent(Id value) const {
    const std::size_t last = std::min<std::size_t>(body_.size(), 8);
    for (std::size_t i = 1; i <= last; ++i)
        if (body_[body_.size() - i].result == value) return &body_[body_.size() - i];
    return nullptr;
}

Id Emitter::materialize(Id value, Id type) { return value != 0 ? value : constant(type, 0.0F); }

Id Emitter::extract(Id composite, unsigned index) {
    const Id type = typeOf(composite);
    if (components(type) == 1) return composite;
    return op(Op::OpCompositeExtract, componentType(type),
              std::vector<ir::Word>{ir::id(composite), ir::literal(index)});
}

Id Emitter::construct(Id type, const std::vector<Id>& parts) {
    if (parts.size() == 1) return parts[0];
    std::vector<ir::Word> words;
    for (const Id p : parts) words.push_back(ir::id(p));
    return op(Op::OpCompositeConstruct, type, words);
}

Id Emitter::callScalar(Id function, Id resultType, const std::vector<Id>& args) {
    std::vector<ir::Word> operands = {ir::id(function)};
    for (const Id a : args) {
        const Id pointer = builder_.typePointer(spv::StorageClass::Function, typeOf(a));
        ir::Instruction variable =
            builder_.make(Op::OpVariable, pointer,
                          {ir::literal(static_cast<std::uint32_t>(spv::StorageClass::Function))});
        const Id v = variable.result;
        variables_.push_back(std::move(variable));
        op(Op::OpStore, 0, {v, a});
        operands.push_back(ir::id(v));
    }
    calledInstructions_ += runtime_.instructions(function);
    passing_ += args.size() + 1;
    return op(Op::OpFunctionCall, resultType, operands);
}

Id Emitter::call(const std::string& name, Id resultType, const std::vector<Id>& args) {
    const Id function = runtime_.function(name);
    if (function == 0) throw std::logic_error("the runtime has no function " + name);
    return callScalar(function, resultType, args);
}

Moments Emitter::callPerComponent(const std::string& name, Id resultType,
                                  const std::vector<Id>& args) {
    const std::vector<Id> parts = callParts(name, resultType, args, 2);
    return {parts[0], parts[1]};
}

std::vector<Id> Emitter::callParts(const std::string& name, Id resultType,
                                   const std::vector<Id>& args, unsigned parts) {
    const unsigned n = components(resultType);
    const Id tuple = floatVector(parts);
    std::vector<std::vector<Id>> values(parts);
    for (unsigned c = 0; c < n; ++c) {
        std::vector<Id> scalars;
        for (const Id a : args) scalars.push_back(components(typeOf(a)) == 1 ? a : extract(a, c));
        const Id result = call(name, tuple, scalars);
        for (unsigned p = 0; p < parts; ++p) values[p].push_back(extract(result, p));
    }
    std::vector<Id> out;
    for (unsigned p = 0; p < parts; ++p) out.push_back(construct(resultType, values[p]));
    return out;
}

Id Emitter::callEach(const std::string& name, Id resultType, const std::vector<Id>& args) {
    return callParts(name, resultType, args, 1)[0];  // a vec1 is a float
}

}  // namespace blc::rules
