// The blc commands, each a thin layer over the library that returns the command's status.
#pragma once

#include "command_line.hpp"

namespace blc::cli {

Status runCompile(const Invocation& inv, const DiagnosticConsumer& diagnostics);
Status runRender(const Invocation& inv, const DiagnosticConsumer& diagnostics);
Status runEval(const Invocation& inv, const DiagnosticConsumer& diagnostics);
Status runCompare(const Invocation& inv, const DiagnosticConsumer& diagnostics);
Status runBench(const Invocation& inv, const DiagnosticConsumer& diagnostics);

}  // namespace blc::cli
