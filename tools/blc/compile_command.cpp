// blc compile: compile a shader for a mode (band-limited by default), write the module or
// print its statistics.
#include "commands.hpp"
#include "blc/output_file.hpp"

#include <iostream>

namespace blc::cli {
namespace {

void printStats(const CompileResult& r, Mode mode) {
    std::cout << "entry: " << r.entry.name << " (" << r.entry.parameterComponents.size()
              << " parameter" << (r.entry.parameterComponents.size() == 1 ? "" : "s") << ", "
              << r.entry.resultComponents << " result component"
              << (r.entry.resultComponents == 1 ? "" : "s") << ")\n"
              << (mode == Mode::Original ? "normalized" : modeName(mode)) << ": " << r.stats.blocks
              << (r.stats.blocks == 1 ? " block, " : " blocks, ") << r.stats.instructions
              << " instructions, " << r.stats.functions << " function"
              << (r.stats.functions == 1 ? "" : "s") << " in the module\n";
    for (const auto& [name, count] : r.stats.opcodes)
        std::cout << "  " << name << ' ' << count << '\n';
}

// One line per varying instruction: where, what, its interval, the rule.
void printReport(const CompileResult& r, const RuleSet& rules) {
    std::cout << "rules (" << ruleSetName(rules) << ") for " << r.rules.size()
              << " varying instruction" << (r.rules.size() == 1 ? "" : "s") << ":\n";
    for (const RuleChoice& c : r.rules) {
        std::cout << "  " << (c.line == 0 ? "(no line)" : c.file + ':' + std::to_string(c.line))
                  << ": " << c.instruction << "  range " << c.range;
        if (!c.domain.empty()) std::cout << "  argument within the domain " << c.domain;
        if (c.rule.empty())
            std::cout << "  no rule\n";
        else
            std::cout << "  rule '" << c.rule << "' of " << c.set << " ("
                      << (c.exact ? "exact" : "approximate") << ", cost " << c.cost << ")\n";
    }
}

}  // namespace

Status runCompile(const Invocation& inv, const DiagnosticConsumer& diagnostics) {
    CompileOptions options;
    if (!optionsWithVariant(inv, &options, diagnostics)) return Status::UsageOrIo;
    options.kernel = kernelFor(inv.mode);
    options.exportFunction = !inv.kernel && !isSampled(options.kernel);
    if (inv.printAfterAll)
        options.afterStep = [](std::string_view step, const std::string& assembly) {
            std::cerr << "; ---- after " << step << " ----\n" << assembly;
        };
    const CompileResult result = compileFile(inv.inputs[0], options, diagnostics);
    if (result.status != Status::Ok) return result.status;
    if (!inv.output.empty()) {
        std::string bytes;
        if (inv.assembly) {
            bytes = disassemble(result.spirv);
        } else {
            bytes.assign(reinterpret_cast<const char*>(result.spirv.data()),
                         result.spirv.size() * sizeof(std::uint32_t));
        }
        if (!writeOutput(inv.output, bytes)) {
            diagnostics({Severity::Error, "", 0, 0, "cannot write '" + inv.output + "'"});
            return Status::UsageOrIo;
        }
    }
    if (inv.report) printReport(result, options.rules);
    if (inv.stats || (inv.output.empty() && !inv.report)) printStats(result, inv.mode);
    return Status::Ok;
}

}  // namespace blc::cli
