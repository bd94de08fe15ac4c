// blc compile: compile a shader for a mode (band-limited by default), write the module or
// print its statistics.
#include "blc/output_file.hpp"
#include "commands.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

namespace blc::cli {
namespace {

// Seconds since the process started, from /proc (in clock ticks: 10 ms at Linux's usual 100 Hz);
// before main that is the loader's, mapping and relocating blc and its libraries. -1 if unknown.
double secondsSinceProcessStart() {
    std::ifstream stat("/proc/self/stat");
    std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    std::istringstream fields(text.substr(text.rfind(')') + 2));  // after the command's name
    std::string field;
    for (int i = 3; i <= 22 && fields >> field; ++i) {
    }
    timespec now{};
    if (field.empty() || clock_gettime(CLOCK_BOOTTIME, &now) != 0) return -1.0;
    return static_cast<double>(now.tv_sec) + now.tv_nsec * 1e-9 -
           std::stod(field) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

// --time-report: each step's time in the order the steps first ran, summed over their runs.
class TimeReport {
public:
    TimeReport() : beforeMain_(secondsSinceProcessStart()) {}
    void add(std::string_view step, double seconds) {
        auto row = std::ranges::find(rows_, step, &Row::name);
        if (row == rows_.end()) row = rows_.insert(row, Row{std::string(step)});
        row->seconds += seconds;
        ++row->runs;
    }
    void print() const {
        const double all =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        std::fprintf(stderr, "time report (wall-clock ms):\n");
        if (beforeMain_ >= 0)
            std::fprintf(stderr,
                         "  %9.1f  before main: loading blc and its libraries (10 ms ticks)\n",
                         beforeMain_ * 1e3);
        std::fprintf(stderr, "  %9.1f  compiling, all steps:\n", all * 1e3);
        for (const Row& row : rows_) {
            const std::string runs =
                row.runs > 1 ? " (" + std::to_string(row.runs) + " runs)" : std::string();
            std::fprintf(stderr, "  %9.1f    %s%s\n", row.seconds * 1e3, row.name.c_str(),
                         runs.c_str());
        }
    }

private:
    struct Row {
        std::string name;
        double seconds = 0.0;
        int runs = 0;
    };
    double beforeMain_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::vector<Row> rows_;
};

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

// A make rule: the output, then the shader and every file it includes (the runtime is part of
// blc itself), with spaces escaped as make reads them.
bool writeDepfile(const Invocation& inv, const CompileResult& result,
                  const DiagnosticConsumer& diagnostics) {
    auto escaped = [](const std::string& path) {
        std::string out;
        for (const char c : path) {
            if (c == ' ' || c == '#') out += '\\';
            if (c == '$') out += '$';
            out += c;
        }
        return out;
    };
    std::string rule = escaped(inv.output) + ":";
    for (const std::string& file : result.dependencies) rule += " " + escaped(file);
    const std::string path = inv.depfile.empty() ? inv.output + ".d" : inv.depfile;
    return writeOutput(path, rule + "\n", diagnostics);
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
    TimeReport times;
    if (inv.timeReport)
        options.stepTime = [&](std::string_view step, double seconds) { times.add(step, seconds); };
    const CompileResult result = compileFile(inv.inputs[0], options, diagnostics);
    if (inv.timeReport) times.print();
    if (result.status != Status::Ok) return result.status;
    if (!inv.output.empty()) {
        std::string bytes;
        if (inv.assembly) {
            bytes = disassemble(result.spirv);
        } else {
            bytes.assign(reinterpret_cast<const char*>(result.spirv.data()),
                         result.spirv.size() * sizeof(std::uint32_t));
        }
        if (!writeOutput(inv.output, bytes, diagnostics)) return Status::UsageOrIo;
    }
    if ((inv.writeDepfile || !inv.depfile.empty()) && !writeDepfile(inv, result, diagnostics))
        return Status::UsageOrIo;
    if (inv.report) printReport(result, options.rules);
    if (inv.stats || (inv.output.empty() && !inv.report)) printStats(result, inv.mode);
    return Status::Ok;
}

}  // namespace blc::cli
