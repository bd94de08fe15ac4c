#include "rules/runtime_library.hpp"

#include "ir/binary.hpp"
#include "ir/builder.hpp"
#include "rules/runtime_spirv.hpp"

#include <memory>
#include <mutex>
#include <set>

namespace blc::rules {

const ir::Module* runtimeLibrary(const DiagnosticConsumer& sink) {
    static std::once_flag once;
    static std::unique_ptr<ir::Module> library;
    static std::string failure;
    std::call_once(once, [] {
        const std::span<const std::uint32_t> words = runtimeSpirv();
        ir::ReadResult read = ir::readModule({words.begin(), words.end()});
        if (!read.module) {
            failure = read.error;
            return;
        }
        library = std::make_unique<ir::Module>(std::move(*read.module));
    });
    if (!library)
        sink({Severity::Error, "", 0, 0, "the compiled runtime library does not read: " + failure});
    return library.get();
}

RuntimeLinker::RuntimeLinker(ir::Module& target, const ir::Module& library)
    : target_(target), library_(library) {
    for (const ir::Function& f : library.functions) byId_[f.def.result] = &f;
    for (const ir::Instruction& name : library.section(ir::Section::DebugName)) {
        if (name.opcode != spv::Op::OpName) continue;
        const auto function = byId_.find(name.operandWord(0));
        if (function == byId_.end()) continue;
        const std::string mangled = ir::decodeString(name.operands, 1);
        const std::string plain = mangled.substr(0, mangled.find('('));  // "f(f1;f1;" -> "f"
        byName_[plain] = function->second;
        names_[function->first] = plain;
    }
}

ir::Id RuntimeLinker::function(const std::string& name) {
    const auto found = byName_.find(name);
    return found == byName_.end() ? 0 : link(*found->second);
}

// A type, constant or extended-instruction import of the library, found or made in the target.
ir::Id RuntimeLinker::global(ir::Id libraryId) {
    if (const auto known = globals_.find(libraryId); known != globals_.end()) return known->second;
    for (const ir::Instruction& import : library_.section(ir::Section::ExtInstImport)) {
        if (import.result != libraryId) continue;
        const std::string set = ir::decodeString(import.operands);
        for (const ir::Instruction& mine : target_.section(ir::Section::ExtInstImport))
            if (ir::decodeString(mine.operands) == set) return globals_[libraryId] = mine.result;
        ir::Instruction copy = import;
        copy.result = target_.freshId();
        target_.section(ir::Section::ExtInstImport).push_back(copy);
        return globals_[libraryId] = copy.result;
    }
    for (const ir::Instruction& g : library_.section(ir::Section::Global)) {
        if (g.result != libraryId) continue;
        std::vector<ir::Word> operands = g.operands;
        for (ir::Word& w : operands)
            if (w.isId) w.value = global(w.value);
        const ir::Id type = g.type != 0 ? global(g.type) : 0;
        return globals_[libraryId] = ir::Builder(target_).unique(g.opcode, type, operands);
    }
    return 0;
}

ir::Id RuntimeLinker::link(const ir::Function& function) {
    if (const auto known = functions_.find(function.def.result); known != functions_.end())
        return known->second;
    // Fresh ids for everything the function defines, first, since blocks refer forward.
    std::map<ir::Id, ir::Id> local;
    auto define = [&](const ir::Instruction& i) {
        if (i.result != 0) local[i.result] = target_.freshId();
    };
    define(function.def);
    functions_[function.def.result] = local[function.def.result];
    for (const ir::Instruction& p : function.params) define(p);
    for (const ir::Block& b : function.blocks) {
        define(b.label);
        for (const ir::Instruction& i : b.body) define(i);
    }
    auto remap = [&](ir::Instruction i) {
        i.loc = {};  // the runtime's own lines would only confuse the user's
        i.explicitLine = false;
        if (i.result != 0) i.result = local.at(i.result);
        if (i.type != 0) i.type = global(i.type);
        for (ir::Word& w : i.operands) {
            if (!w.isId) continue;
            if (const auto l = local.find(w.value); l != local.end()) {
                w.value = l->second;
            } else if (const auto callee = byId_.find(w.value); callee != byId_.end()) {
                w.value = link(*callee->second);
            } else {
                w.value = global(w.value);
            }
        }
        return i;
    };
    ir::Function copy;
    copy.def = remap(function.def);
    for (const ir::Instruction& p : function.params) copy.params.push_back(remap(p));
    for (const ir::Block& b : function.blocks) {
        ir::Block block;
        block.label = remap(b.label);
        for (const ir::Instruction& i : b.body) block.body.push_back(remap(i));
        copy.blocks.push_back(std::move(block));
    }
    copy.end = remap(function.end);
    // What inlining a call adds: the body without its return and the loads of its parameters.
    std::set<ir::Id> params;
    for (const ir::Instruction& p : copy.params) params.insert(p.result);
    std::size_t& size = sizes_[copy.id()];
    for (const ir::Block& b : copy.blocks)
        for (const ir::Instruction& i : b.body)
            size += i.opcode != spv::Op::OpReturnValue && i.opcode != spv::Op::OpReturn &&
                    !(i.opcode == spv::Op::OpLoad && params.contains(i.operandWord(0)));
    target_.functions.push_back(std::move(copy));
    // Named without the parameter mangling, so that dumps read %blc_sin_moments.
    if (const auto name = names_.find(function.def.result); name != names_.end()) {
        ir::Instruction debugName;
        debugName.opcode = spv::Op::OpName;
        debugName.operands = ir::encodeString(name->second);
        debugName.operands.insert(debugName.operands.begin(),
                                  ir::id(functions_.at(function.def.result)));
        target_.section(ir::Section::DebugName).push_back(std::move(debugName));
    }
    return functions_.at(function.def.result);
}

}  // namespace blc::rules
