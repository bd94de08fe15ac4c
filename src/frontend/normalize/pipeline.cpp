#include "frontend/normalize/pipeline.hpp"

#include "frontend/composer.hpp"

#include "ir/binary.hpp"
#include "ir/text.hpp"

namespace blc::frontend {
namespace {

// Public spirv-opt passes where they do the job (docs/toolchain.md), own steps where they do not.
std::vector<std::unique_ptr<Step>> makeSteps() {
    std::vector<std::unique_ptr<Step>> steps;
    auto opt = [&](const char* flag) { steps.push_back(makeOptimizerStep({flag})); };
    // Locals to SSA values; run again after unrolling, which makes array indices constant.
    auto promoteLocals = [&] {
        opt("--scalar-replacement=0");
        opt("--convert-local-access-chains");
        opt("--eliminate-local-single-block");
        opt("--eliminate-local-single-store");
        opt("--ssa-rewrite");
        opt("--eliminate-dead-code-aggressive");  // ssa-rewrite leaves the stores it made dead
        opt("--ccp");
    };
    steps.push_back(makeCheckUnsupportedStep());
    steps.push_back(makeCheckLoopsEndStep());  // before spirv-opt removes an endless loop
    opt("--merge-return");  // early returns, so that every function can be inlined
    steps.push_back(makeCheckInlinedSizeStep());  // before inlining does the work it bounds
    opt("--inline-entry-points-exhaustive");
    steps.push_back(makeCheckCallsInlinedStep());
    opt("--eliminate-dead-functions");
    opt("--private-to-local");
    promoteLocals();
    steps.push_back(makeMarkLoopsForUnrollStep());
    steps.push_back(makeCheckUnrolledSizeStep());  // before unrolling does the work it bounds
    opt("--loop-unroll");
    opt("--ccp");  // the unrolled counters become constants, and so do array indices
    promoteLocals();
    opt("--eliminate-dead-branches");
    steps.push_back(makeUnrollLoopsWithExitsStep());  // the loops spirv-opt's unroller leaves
    steps.push_back(makeCheckLoopsUnrolledStep());
    steps.push_back(makeFlattenBranchesStep());
    opt("--simplify-instructions");
    opt("--eliminate-insert-extract");
    opt("--redundancy-elimination");
    opt("--eliminate-dead-code-aggressive");
    return steps;
}

}  // namespace

void reportAt(const ir::Module& module, const ir::SourceLoc& loc, const std::string& message,
              const NormalizeContext& context, const std::string& token) {
    Diagnostic d{Severity::Error, "", 0, 0, message};
    d.token = token;
    if (loc.valid()) {
        d.file = module.stringOf(loc.file);
        d.line = loc.line;
        d.column = loc.column;
    }
    context.sink(d);
}

ir::SourceLoc firstUserLocation(const ir::Module& module, const ir::Function& f) {
    for (const ir::Block& b : f.blocks)
        for (const ir::Instruction& inst : b.body)
            if (inst.loc.valid() && module.stringOf(inst.loc.file) != kWrapperName) return inst.loc;
    return {};
}

ir::Function* entryFunction(ir::Module& module) {
    const auto& entryPoints = module.section(ir::Section::EntryPoint);
    if (entryPoints.empty()) return nullptr;
    return module.findFunction(entryPoints.front().operandWord(1));
}

namespace {

// One step, timed and printed as the options ask.
Status runStep(Step& step, ir::Module& module, NormalizeContext& context) {
    const CompileOptions& options = context.options;
    Status status = Status::Internal;
    timed(options, step.name(), [&] { status = step.run(module, context); });
    if (status != Status::Ok) return status;
    if (entryFunction(module) == nullptr) {
        context.sink({Severity::Error, "", 0, 0, "step " + step.name() + " lost the entry point"});
        return Status::Internal;
    }
    if (options.afterStep) options.afterStep(step.name(), ir::disassemble(ir::writeModule(module)));
    return Status::Ok;
}

}  // namespace

Status runSteps(const std::vector<std::unique_ptr<Step>>& steps, ir::Module& module,
                NormalizeContext& context) {
    // Unless each step is to be seen, consecutive spirv-opt steps are gathered into one run.
    const bool watched = context.options.stepTime || context.options.afterStep;
    std::vector<std::string> gathered;
    auto runGathered = [&] {
        if (gathered.empty()) return Status::Ok;
        const std::unique_ptr<Step> passes = makeOptimizerStep(std::move(gathered));
        gathered.clear();
        return runStep(*passes, module, context);
    };
    for (const auto& step : steps) {
        if (const std::vector<std::string>* flags = step->optimizerFlags(); flags && !watched) {
            gathered.insert(gathered.end(), flags->begin(), flags->end());
            continue;
        }
        if (const Status s = runGathered(); s != Status::Ok) return s;
        if (const Status s = runStep(*step, module, context); s != Status::Ok) return s;
    }
    return runGathered();
}

Status normalize(ir::Module& module, const CompileOptions& options,
                 const DiagnosticConsumer& sink) {
    NormalizeContext context{options, sink, {}};
    return runSteps(makeSteps(), module, context);
}

}  // namespace blc::frontend
