// One normalization step: a named transform of the module, like a spirv-opt pass.
#pragma once

#include "blc/compiler.hpp"
#include "ir/module.hpp"

#include <chrono>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace blc::frontend {

struct NormalizeContext {
    const CompileOptions& options;
    const DiagnosticConsumer& sink;
    std::vector<ir::SourceLoc> loops;  // loop headers seen before unrolling
};

// A step reports refusals itself (at their source line) and returns the status to stop with.
class Step {
public:
    virtual ~Step() = default;
    virtual std::string name() const = 0;
    virtual Status run(ir::Module& module, NormalizeContext& context) = 0;
    // The spirv-opt flags the step runs, if it is nothing but spirv-opt passes.
    virtual const std::vector<std::string>* optimizerFlags() const { return nullptr; }
};

// Runs `work`; tells options.stepTime its wall-clock seconds under `step`, when asked.
template <typename Work>
void timed(const CompileOptions& options, std::string_view step, Work&& work) {
    const auto start = std::chrono::steady_clock::now();
    work();
    if (options.stepTime)
        options.stepTime(
            step, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

// Runs the steps in order, stopping at the first that fails or loses the entry point; each is
// timed and printed as the options ask (stepTime, afterStep). Where neither asks, consecutive
// spirv-opt steps run as one optimizer run: the same passes, without converting the module
// between them.
Status runSteps(const std::vector<std::unique_ptr<Step>>& steps, ir::Module& module,
                NormalizeContext& context);

// Sends an error at an instruction's source position (OpLine), or at the user's file; `token`
// is the construct as written, for its column (Diagnostic::token).
void reportAt(const ir::Module& module, const ir::SourceLoc& loc, const std::string& message,
              const NormalizeContext& context, const std::string& token = "");

// The first source position in `f` that is the user's (not the kernel wrapper's); none if none.
ir::SourceLoc firstUserLocation(const ir::Module& module, const ir::Function& f);

// The function the entry point names (the wrapper main, with the shader inlined into it).
ir::Function* entryFunction(ir::Module& module);

// spirv-opt's passes by their flags ("--ccp"), run as one step.
std::unique_ptr<Step> makeOptimizerStep(std::vector<std::string> flags);
std::unique_ptr<Step> makeCheckUnsupportedStep();
std::unique_ptr<Step> makeCheckInlinedSizeStep();
std::unique_ptr<Step> makeCheckCallsInlinedStep();
std::unique_ptr<Step> makeMarkLoopsForUnrollStep();
std::unique_ptr<Step> makeCheckLoopsEndStep();
std::unique_ptr<Step> makeCheckUnrolledSizeStep();
std::unique_ptr<Step> makeUnrollLoopsWithExitsStep();
std::unique_ptr<Step> makeCheckLoopsUnrolledStep();
std::unique_ptr<Step> makeFlattenBranchesStep();

}  // namespace blc::frontend
