#include "codegen/glsl_function.hpp"

#include "codegen/export_function.hpp"
#include "codegen/spirv_cross_glsl.hpp"
#include "ir/binary.hpp"
#include "ir/builder.hpp"

#include <map>
#include <sstream>
#include <stdexcept>

namespace blc::codegen {
namespace {

using ir::Id;
using spv::Op;

// The GLSL type of `n` floats.
std::string floats(unsigned n) { return n == 1 ? "float" : "vec" + std::to_string(n); }

void setName(ir::Module& module, Id id, const std::string& name) {
    auto& names = module.section(ir::Section::DebugName);
    std::erase_if(names, [&](const ir::Instruction& i) {
        return i.opcode == Op::OpName && i.operandWord(0) == id;
    });
    ir::Instruction debugName;
    debugName.opcode = Op::OpName;
    debugName.operands = ir::encodeString(name);
    debugName.operands.insert(debugName.operands.begin(), ir::id(id));
    names.push_back(std::move(debugName));
}

// Each phi a variable of the function: the phi a load of it, each incoming value stored at the
// end of its block. SPIRV-Cross 2021.01 writes phis as such assignments itself, but loses the
// one on the edge by which a `for` condition leaves to the merge block (a flag that a `break`
// sets came out uninitialised where the loop ran to its end); with no phis left, its text
// assigns what the module stores.
void storePhisInVariables(ir::Module& module, ir::Function& function) {
    ir::Builder builder(module);
    std::map<Id, ir::Block*> blocks;
    for (ir::Block& b : function.blocks) blocks[b.id()] = &b;
    std::vector<ir::Instruction> variables;
    for (ir::Block& b : function.blocks)
        for (ir::Instruction& inst : b.body) {
            if (inst.opcode != Op::OpPhi) break;
            const Id pointer = builder.typePointer(spv::StorageClass::Function, inst.type);
            ir::Instruction variable = builder.make(
                Op::OpVariable, pointer,
                {ir::literal(static_cast<std::uint32_t>(spv::StorageClass::Function))});
            for (std::size_t k = 0; k + 1 < inst.operands.size(); k += 2) {
                const Id value = inst.operandWord(k);
                const ir::Instruction* global = builder.findGlobal(value);
                if (global != nullptr && global->opcode == Op::OpUndef) continue;
                std::vector<ir::Instruction>& from = blocks.at(inst.operandWord(k + 1))->body;
                auto end = from.end() - 1;  // before the terminator and its merge instruction
                if (end != from.begin() && ((end - 1)->opcode == Op::OpSelectionMerge ||
                                            (end - 1)->opcode == Op::OpLoopMerge))
                    --end;
                from.insert(end, builder.make(Op::OpStore, 0,
                                              {ir::id(variable.result), ir::id(value)}, inst.loc));
            }
            inst.opcode = Op::OpLoad;
            inst.operands = {ir::id(variable.result)};
            variables.push_back(std::move(variable));
        }
    std::vector<ir::Instruction>& first = function.blocks.front().body;
    first.insert(first.begin(), variables.begin(), variables.end());
}

// SPIRV-Cross writes GLSL only for what an entry point reaches: the library made a compute
// module whose main calls the function once (with null arguments), its linkage dropped.
std::vector<std::uint32_t> moduleAroundFunction(ir::Module module, const CompileOptions& options,
                                                const EntrySignature& entry) {
    if (module.functions.size() != 1) throw std::logic_error("not one exported function");
    const bool bandlimited = isBandlimited(options.kernel);
    std::erase_if(module.section(ir::Section::Capability), [](const ir::Instruction& i) {
        return i.operandWord(0) == static_cast<std::uint32_t>(spv::Capability::Linkage);
    });
    std::erase_if(module.section(ir::Section::Annotation), [](const ir::Instruction& i) {
        return i.opcode == Op::OpDecorate &&
               i.operandWord(1) == static_cast<std::uint32_t>(spv::Decoration::LinkageAttributes);
    });
    storePhisInVariables(module, module.functions.front());
    const ir::Function& function = module.functions.front();
    const std::string name = exportedName(entry, options.kernel);
    const std::vector<std::string> parameters =
        glslParameters(entry, bandlimited, options.outputVariance);
    if (parameters.size() != function.params.size())
        throw std::logic_error("the function's parameters are not the entry's");
    for (std::size_t k = 0; k < parameters.size(); ++k)
        setName(module, function.params[k].result, parameters[k]);
    // What GLSL declares at file scope (arrays and structs of constants, undefined values) gets
    // the function's name, so that two functions included in one shader cannot collide.
    std::vector<Id> global;
    for (const ir::Instruction& g : module.section(ir::Section::Global))
        if (g.opcode == Op::OpConstantComposite || g.opcode == Op::OpTypeStruct ||
            g.opcode == Op::OpUndef || g.opcode == Op::OpVariable || g.opcode == Op::OpConstantNull)
            global.push_back(g.result);
    for (const Id id : global) setName(module, id, name + "_" + std::to_string(id));

    ir::Builder builder(module);
    const Id voidType = builder.typeVoid();
    const Id actionType = builder.unique(Op::OpTypeFunction, 0, {ir::id(voidType)});
    ir::Function main;
    main.def = builder.make(Op::OpFunction, voidType, {ir::literal(0), ir::id(actionType)});
    ir::Block block;
    block.label = builder.make(Op::OpLabel, 0, {});
    std::vector<ir::Word> call = {ir::id(function.id())};
    for (const ir::Instruction& param : function.params) {
        const ir::Instruction* type = builder.findGlobal(param.type);
        if (type != nullptr && type->opcode == Op::OpTypePointer) {
            ir::Instruction variable = builder.make(
                Op::OpVariable, param.type,
                {ir::literal(static_cast<std::uint32_t>(spv::StorageClass::Function))});
            call.push_back(ir::id(variable.result));
            block.body.push_back(std::move(variable));
        } else {
            // A null constant, which SPIRV-Cross writes in place (an undefined value it
            // would declare at file scope).
            call.push_back(ir::id(builder.unique(Op::OpConstantNull, param.type, {})));
        }
    }
    block.body.push_back(builder.make(Op::OpFunctionCall, function.def.type, call));
    block.body.push_back(builder.make(Op::OpReturn, 0, {}));
    main.blocks.push_back(std::move(block));
    main.end = builder.make(Op::OpFunctionEnd, 0, {});

    ir::Instruction entryPoint;
    entryPoint.opcode = Op::OpEntryPoint;
    entryPoint.operands = {ir::literal(static_cast<std::uint32_t>(spv::ExecutionModel::GLCompute)),
                           ir::id(main.def.result)};
    for (const ir::Word& w : ir::encodeString("main")) entryPoint.operands.push_back(w);
    module.section(ir::Section::EntryPoint).push_back(std::move(entryPoint));
    ir::Instruction localSize;
    localSize.opcode = Op::OpExecutionMode;
    localSize.operands = {ir::id(main.def.result),
                          ir::literal(static_cast<std::uint32_t>(spv::ExecutionMode::LocalSize)),
                          ir::literal(1), ir::literal(1), ir::literal(1)};
    module.section(ir::Section::ExecutionMode).push_back(std::move(localSize));
    module.functions.push_back(std::move(main));
    return ir::writeModule(module);
}

// SPIRV-Cross's text without its first lines (#version, the compute stage's layout) and
// without main, which it writes last: the function and what it declares.
std::string withoutMain(const std::string& glsl) {
    const std::size_t main = glsl.rfind("\nvoid main()\n");
    if (main == std::string::npos) throw std::logic_error("SPIRV-Cross wrote no main");
    std::istringstream lines(glsl.substr(0, main));
    std::string kept;
    for (std::string line; std::getline(lines, line);) {
        if (line.starts_with("#version") || line.starts_with("layout(local_size")) continue;
        if (kept.empty() && line.empty()) continue;
        kept += line + "\n";
    }
    if (kept.find("layout(") != std::string::npos || kept.find("#extension") != std::string::npos)
        throw std::logic_error("the function needs declarations of the whole shader");
    // SPIRV-Cross declares the variance's pointer inout; the function only writes it, on its
    // one return, as the library's `out` parameter does.
    const std::size_t inout = kept.find("inout ");
    if (inout != std::string::npos &&
        kept.compare(kept.find(' ', inout + 6), 11, " variance)\n") == 0)
        kept.erase(inout, 2);
    return kept;
}

}  // namespace

Status glslFunction(const ir::Module& exported, const CompileOptions& options,
                    const EntrySignature& entry, std::string* text,
                    const DiagnosticConsumer& sink) {
    try {
        std::string error;
        const std::optional<std::string> glsl =
            spirvToGlsl(moduleAroundFunction(exported, options, entry), &error);
        if (!glsl) throw std::logic_error("SPIRV-Cross: " + error);
        *text = withoutMain(*glsl);
        return Status::Ok;
    } catch (const std::logic_error& bug) {
        sink({Severity::Error, "", 0, 0, std::string("writing GLSL: ") + bug.what()});
        return Status::Internal;
    }
}

std::vector<std::string> glslParameters(const EntrySignature& entry, bool bandlimited,
                                        bool outputVariance) {
    std::vector<std::string> parameters;
    for (std::size_t p = 0; p < entry.parameterNames.size(); ++p) {
        parameters.push_back(entry.parameterNames[p]);
        if (bandlimited && isSmoothed(entry, p))
            parameters.push_back(entry.parameterNames[p] + "_variance");
    }
    if (bandlimited && outputVariance) parameters.push_back("variance");
    return parameters;
}

std::string fragmentShader(const std::string& function, const EntrySignature& entry,
                           bool bandlimited) {
    const std::string name = exportedName(entry, bandlimited ? Kernel::Bandlimited : Kernel::Point);
    std::ostringstream s;
    s << "#version 450\n\n" << function << "\n";
    for (std::size_t p = 0; p < entry.parameterNames.size(); ++p)
        s << "layout(location = " << p << ") in " << floats(entry.parameterComponents[p]) << ' '
          << entry.parameterNames[p] << ";\n";
    const std::vector<std::string> arguments = glslParameters(entry, bandlimited, false);
    s << "layout(location = 0) out vec4 blc_color;\n\nvoid main()\n{\n";
    if (bandlimited)
        s << "    // Each smoothed input's variance is its pixel footprint: sigma = 0.5 px for an\n"
             "    // input that moves one unit per pixel (docs/renderer.md).\n";
    for (std::size_t p = 0; p < entry.parameterNames.size(); ++p) {
        if (!bandlimited || !isSmoothed(entry, p)) continue;
        const std::string& x = entry.parameterNames[p];
        s << "    " << floats(entry.parameterComponents[p]) << ' ' << x
          << "_variance = 0.25 * (dFdx(" << x << ") * dFdx(" << x << ") + dFdy(" << x << ") * dFdy("
          << x << "));\n";
    }
    const unsigned m = entry.resultComponents;
    s << "    " << floats(m) << " value = " << name << '(';
    for (std::size_t k = 0; k < arguments.size(); ++k) s << (k == 0 ? "" : ", ") << arguments[k];
    s << ");\n    blc_color = ";
    switch (m) {
        case 1: s << "vec4(vec3(value), 1.0)"; break;
        case 2: s << "vec4(value, 0.0, 1.0)"; break;
        case 3: s << "vec4(value, 1.0)"; break;
        default: s << "value"; break;
    }
    s << ";\n}\n";
    return s.str();
}

}  // namespace blc::codegen
