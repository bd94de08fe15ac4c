// The blc command: parses arguments and runs one command.
#include "commands.hpp"
#include "reporter.hpp"

#include <iostream>

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    const auto inv = blc::cli::parse(args);
    if (!inv) return static_cast<int>(blc::Status::UsageOrIo);
    using Command = blc::cli::Invocation::Command;
    blc::cli::Reporter reporter;
    const blc::DiagnosticConsumer diagnostics = reporter.consumer();
    switch (inv->command) {
        case Command::Help: std::cout << inv->help; return 0;
        case Command::Version: std::cout << "blc " << blc::version() << '\n'; return 0;
        case Command::Compile: return reporter.finish(blc::cli::runCompile(*inv, diagnostics));
        case Command::Render: return reporter.finish(blc::cli::runRender(*inv, diagnostics));
        case Command::Eval: return reporter.finish(blc::cli::runEval(*inv, diagnostics));
        case Command::Compare: return reporter.finish(blc::cli::runCompare(*inv, diagnostics));
        case Command::Bench: return reporter.finish(blc::cli::runBench(*inv, diagnostics));
        case Command::Tune: return reporter.finish(blc::cli::runTune(*inv, diagnostics));
    }
    return reporter.finish(blc::Status::Internal);
}
