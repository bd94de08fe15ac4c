// The public compile API: front end, normalization, validation, statistics.
#include "blc/compiler.hpp"

#include "codegen/bandlimit.hpp"
#include "codegen/export_function.hpp"
#include "codegen/glsl_function.hpp"
#include "frontend/exact_arithmetic.hpp"
#include "frontend/front_end.hpp"
#include "frontend/normalize/pipeline.hpp"
#include "frontend/source_file.hpp"
#include "ir/binary.hpp"
#include "ir/glsl_std_450_names.hpp"
#include "ir/text.hpp"

#include <spirv-tools/libspirv.hpp>

#include <cctype>

namespace blc {
namespace {

// "OpFMul", or "GLSL.std.450 Sin" for extended instructions.
std::string opcodeName(const ir::Module& module, const ir::Instruction& inst) {
    if (inst.opcode == spv::Op::OpExtInst) {
        std::string set;
        for (const ir::Instruction& import : module.section(ir::Section::ExtInstImport))
            if (import.result == inst.operandWord(0)) set = ir::decodeString(import.operands);
        const char* name =
            set == "GLSL.std.450" ? ir::glslStd450Name(inst.operandWord(1)) : nullptr;
        return set + " " + (name != nullptr ? name : std::to_string(inst.operandWord(1)));
    }
    return std::string("Op") + spvOpcodeString(static_cast<std::uint32_t>(inst.opcode));
}

// glslang embeds the whole composed unit (runtime and wrapper included) in OpSource; keep the
// language and file, drop the text, so modules and dumps stay small.
void dropEmbeddedSource(ir::Module& module) {
    auto& debug = module.section(ir::Section::DebugSource);
    std::erase_if(debug,
                  [](const ir::Instruction& i) { return i.opcode == spv::Op::OpSourceContinued; });
    for (ir::Instruction& inst : debug)
        if (inst.opcode == spv::Op::OpSource && inst.operands.size() > 3) inst.operands.resize(3);
}

ModuleStats statistics(ir::Module& module) {
    ModuleStats stats;
    stats.functions = module.functions.size();
    const ir::Function* entry = frontend::entryFunction(module);
    if (entry == nullptr && module.functions.size() == 1) entry = &module.functions[0];  // exported
    if (entry != nullptr) {
        stats.blocks = entry->blocks.size();
        for (const ir::Block& b : entry->blocks)
            for (const ir::Instruction& inst : b.body) {
                ++stats.instructions;
                ++stats.opcodes[opcodeName(module, inst)];
            }
    }
    return stats;
}

}  // namespace

unsigned smoothedComponents(const EntrySignature& entry) {
    unsigned n = 0;
    for (const std::size_t p : entry.smoothed) n += entry.parameterComponents.at(p);
    return n;
}

InputLayout inputLayout(const EntrySignature& entry) {
    InputLayout layout;
    for (const unsigned c : entry.parameterComponents) {
        layout.means.push_back(layout.stride);
        layout.stride += c;
    }
    for (const std::size_t p : entry.smoothed) {
        layout.variances.push_back(layout.stride);
        layout.stride += entry.parameterComponents.at(p);
    }
    return layout;
}

unsigned inputStride(const EntrySignature& entry) { return inputLayout(entry).stride; }

unsigned resultStride(const EntrySignature& entry, Kernel kernel) {
    const bool twice = kernel == Kernel::SampleMeanAndError || kernel == Kernel::Bandlimited;
    return entry.resultComponents * (twice ? 2 : 1);
}

namespace {

using frontend::timed;

CompileResult compileLocated(std::string_view source, const std::string& name,
                             const CompileOptions& options, const DiagnosticConsumer& diagnostics,
                             frontend::SourceIndex* sources);

// The front end and, where the kernel takes it, normalization: the module in *module, the texts
// read in *sources, and the result's status, entry, dependencies and kernel.
CompileResult frontEnd(std::string_view source, const std::string& name,
                       const CompileOptions& options, const DiagnosticConsumer& diagnostics,
                       frontend::SourceIndex* sources, std::optional<ir::Module>* module) {
    auto refuse = [&](const std::string& why) {
        diagnostics({Severity::Error, "", 0, 0, why});
        CompileResult refused;
        refused.status = Status::UsageOrIo;
        return refused;
    };
    if (options.glsl && !options.exportFunction)
        return refuse("GLSL is written for an exported function: set exportFunction too");
    if (options.outputVariance && options.kernel == Kernel::BandlimitedMean)
        return refuse("the band-limited kernel of the mean alone has no variance to write");
    if (options.exportFunction && (isSampled(options.kernel) || !options.normalize))
        return refuse(
            "only the original and the band-limited shader can be exported as a function; a "
            "sampled kernel is a compute shader only");
    if (isSampled(options.kernel)) {
        // Sampled kernels are not normalized, but the shader must pass normalization's checks
        // as for every other mode: compile the point kernel first.
        CompileOptions point = options;
        point.kernel = Kernel::Point;
        point.normalize = true;
        point.afterStep = nullptr;
        CompileResult checked = compileLocated(source, name, point, diagnostics, sources);
        if (checked.status != Status::Ok) return checked;
    }
    CompileResult result;
    frontend::FrontEndOutput glsl;
    timed(options, "glslang", [&] {
        result.status =
            frontend::compileGlsl(std::string(source), name, options, sources, &glsl, diagnostics);
    });
    result.entry = glsl.entry;
    result.dependencies = glsl.dependencies;
    result.kernel = options.kernel;
    if (result.status != Status::Ok) return result;
    if (isSampled(options.kernel) && smoothedComponents(glsl.entry) > 4) {
        diagnostics({Severity::Error, name, 0, 0,
                     "supersampling draws at most 4 smoothed components; this entry smooths " +
                         std::to_string(smoothedComponents(glsl.entry)) +
                         " (smooth fewer parameters with --smooth)"});
        result.status = Status::Unsupported;
        return result;
    }

    ir::ReadResult read = ir::readModule(glsl.spirv);
    if (!read.module) {
        diagnostics({Severity::Error, "", 0, 0, "cannot read glslang's module: " + read.error});
        result.status = Status::Internal;
        return result;
    }
    dropEmbeddedSource(*read.module);
    if (options.exactArithmetic) frontend::forbidContraction(*read.module);
    if (options.afterStep)
        options.afterStep("glslang", ir::disassemble(ir::writeModule(*read.module)));
    if ((options.normalize && options.kernel == Kernel::Point) || isBandlimited(options.kernel)) {
        result.status = frontend::normalize(*read.module, options, diagnostics);
        if (result.status != Status::Ok) return result;
    }
    *module = std::move(*read.module);
    return result;
}

// What the GLSL function is, where it came from and how to call it.
std::string glslHeader(const CompileResult& result, const CompileOptions& options) {
    const bool bandlimited = isBandlimited(options.kernel);
    const EntrySignature& entry = result.entry;
    const std::string name = codegen::exportedName(entry, options.kernel);
    const std::string source = result.dependencies.empty() ? "" : " of " + result.dependencies[0];
    const std::string by = ", written by blc " + std::string(version());
    if (!bandlimited) return "// " + name + ": the normalized " + name + source + by + ".\n";
    std::string parameters;
    for (const std::string& p : codegen::glslParameters(entry, true, false))
        parameters += (parameters.empty() ? "" : ", ") + p;
    if (options.outputVariance) parameters += ", out variance";
    std::string original;
    std::string laws;
    for (std::size_t p = 0; p < entry.parameterNames.size(); ++p) {
        const std::string& x = entry.parameterNames[p];
        const bool smoothed = codegen::isSmoothed(entry, p);
        std::string upper = x;
        upper[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(upper[0])));
        if (upper == x) upper += "_";
        original += (p == 0 ? "" : ", ") + (smoothed ? upper : x);
        if (smoothed)
            laws += (laws.empty() ? "" : ", ") + upper + " ~ N(" + x + ", " + x + "_variance)";
    }
    return "// " + name + source + by + " with the rules " + ruleSetName(options.rules) +
           (options.ruleAt.empty() ? "" : " (others on chosen lines)") + ".\n// " + name + "(" +
           parameters + ") is the mean of " + entry.name + "(" + original + ") for " + laws +
           (entry.smoothed.size() > 1 ? " independent" : "") + ", each component independent" +
           (options.outputVariance ? "; it writes the variance to `variance`" : "") +
           ".\n// GLSL 450, for any stage (docs/renderer.md).\n";
}

// Band-limiting where the kernel asks for it, the export, validation: `result` from frontEnd
// completed with the module.
CompileResult finish(ir::Module& module, CompileResult result, const CompileOptions& options,
                     const DiagnosticConsumer& diagnostics) {
    if (isBandlimited(options.kernel)) {
        result.status =
            codegen::bandlimit(module, options, result.entry, diagnostics, &result.rules);
        if (result.status != Status::Ok) return result;
    }
    if (options.exportFunction) {
        timed(options, "export", [&] {
            result.status = codegen::exportFunction(module, options, result.entry, diagnostics);
        });
        if (result.status != Status::Ok) return result;
    }
    std::vector<std::uint32_t> normalized;
    std::string invalid;
    timed(options, "write and validate", [&] {
        normalized = ir::writeModule(module);
        invalid = ir::validate(normalized, options.exportFunction);
    });
    if (!invalid.empty()) {
        diagnostics({Severity::Error, "", 0, 0, "the module does not validate: " + invalid});
        result.status = Status::Internal;
        return result;
    }
    if (options.glsl) {
        std::string function;
        timed(options, "write GLSL", [&] {
            result.status =
                codegen::glslFunction(module, options, result.entry, &function, diagnostics);
        });
        if (result.status != Status::Ok) return result;
        result.glsl = glslHeader(result, options) + function;
    }
    result.stats = statistics(module);
    result.spirv = std::move(normalized);
    return result;
}

// compileSource with `diagnostics` already located by `sources`.
CompileResult compileLocated(std::string_view source, const std::string& name,
                             const CompileOptions& options, const DiagnosticConsumer& diagnostics,
                             frontend::SourceIndex* sources) {
    std::optional<ir::Module> module;
    CompileResult result = frontEnd(source, name, options, diagnostics, sources, &module);
    if (result.status != Status::Ok) return result;
    return finish(*module, std::move(result), options, diagnostics);
}

DiagnosticConsumer orDiscard(const DiagnosticConsumer& consumer) {
    return consumer ? consumer : [](const Diagnostic&) {};
}

}  // namespace

CompileResult compileSource(std::string_view source, const std::string& name,
                            const CompileOptions& options, const DiagnosticConsumer& consumer) {
    frontend::SourceIndex sources;
    return compileLocated(source, name, options, sources.locating(orDiscard(consumer)), &sources);
}

struct NormalizedShader::State {
    frontend::SourceIndex sources;  // for the later compiles' diagnostics
    CompileOptions options;
    CompileResult result;  // the front end's: status, entry, dependencies
    ir::Module module;
};

NormalizedShader::NormalizedShader(std::unique_ptr<State> state) : state_(std::move(state)) {}
NormalizedShader::~NormalizedShader() = default;
const EntrySignature& NormalizedShader::entry() const { return state_->result.entry; }

std::unique_ptr<NormalizedShader> normalizeFile(const std::string& path,
                                                const CompileOptions& options,
                                                const DiagnosticConsumer& consumer,
                                                Status* status) {
    const DiagnosticConsumer diagnostics = orDiscard(consumer);
    std::optional<std::string> text = frontend::readSourceFile(path, diagnostics);
    if (!text) {
        *status = Status::UsageOrIo;
        return nullptr;
    }
    auto state = std::make_unique<NormalizedShader::State>();
    state->options = options;
    if (options.kernel != Kernel::BandlimitedMean) state->options.kernel = Kernel::Bandlimited;
    std::optional<ir::Module> module;
    state->result = frontEnd(*text, path, state->options, state->sources.locating(diagnostics),
                             &state->sources, &module);
    *status = state->result.status;
    if (*status != Status::Ok) return nullptr;
    state->module = std::move(*module);
    return std::make_unique<NormalizedShader>(std::move(state));
}

CompileResult compileNormalized(const NormalizedShader& shader, const CompileOptions& rules,
                                const DiagnosticConsumer& consumer) {
    const NormalizedShader::State& state = *shader.state_;
    CompileOptions options = state.options;
    options.rules = rules.rules;
    options.ruleAt = rules.ruleAt;
    options.fallbackToMean = rules.fallbackToMean;
    options.stepTime = rules.stepTime;
    options.afterStep = rules.afterStep;
    ir::Module module = state.module;
    return finish(module, state.result, options, state.sources.locating(orDiscard(consumer)));
}

CompileResult compileFile(const std::string& path, const CompileOptions& options,
                          const DiagnosticConsumer& consumer) {
    const DiagnosticConsumer diagnostics = orDiscard(consumer);
    std::optional<std::string> text = frontend::readSourceFile(path, diagnostics);
    if (!text) {
        CompileResult result;
        result.status = Status::UsageOrIo;
        return result;
    }
    return compileSource(*text, path, options, diagnostics);
}

std::string fragmentShader(const CompileResult& result) {
    return codegen::fragmentShader(result.glsl, result.entry, isBandlimited(result.kernel));
}

std::string disassemble(const std::vector<std::uint32_t>& spirv) { return ir::disassemble(spirv); }

std::string_view version() { return BLC_VERSION; }

}  // namespace blc
