// The blc commands, each a thin layer over the library that returns the command's status.
#pragma once

#include "command_line.hpp"

#include "blc/evaluate.hpp"

namespace blc::cli {

Status runCompile(const Invocation& inv, const DiagnosticConsumer& diagnostics);
Status runRender(const Invocation& inv, const DiagnosticConsumer& diagnostics);
Status runEval(const Invocation& inv, const DiagnosticConsumer& diagnostics);
Status runCompare(const Invocation& inv, const DiagnosticConsumer& diagnostics);
Status runBench(const Invocation& inv, const DiagnosticConsumer& diagnostics);
Status runTune(const Invocation& inv, const DiagnosticConsumer& diagnostics);
Status runKernelFigure(const Invocation& inv, Evaluator& evaluator,
                       const DiagnosticConsumer& diagnostics);

}  // namespace blc::cli
