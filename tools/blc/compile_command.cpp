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
#include <map>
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

// Per source line, its varying instructions' total cost, then its instructions grouped by what
// they are, their interval and their rule. Instructions on no line of the user's (the input's
// construction in blc's wrapper, selects that flattening made) come last.
void printReport(const CompileResult& r, const RuleSet& rules) {
    using Line = std::pair<std::string, unsigned>;  // ("", 0): no line of the user's
    auto lineOf = [](const RuleChoice& c) {
        return c.line == 0 || c.file.starts_with('<') ? Line{} : Line{c.file, c.line};
    };
    auto row = [](const RuleChoice& c) {
        std::string text = c.glsl + "  " + c.type;
        if (!c.range.empty()) text += "  range " + c.range;
        if (c.type.starts_with("bool") || c.type.starts_with("bvec"))
            text += "  carried as its probability";
        if (!c.domain.empty()) text += "  argument within the domain " + c.domain;
        if (c.rule.empty()) return text + "  no rule";
        return text + "  rule '" + c.rule + "' of " + c.set + " (" +
               (c.exact ? "exact" : "approximate") + ", cost " + std::to_string(c.cost) + ")";
    };
    struct Group {
        unsigned cost = 0;
        std::size_t count = 0;
        std::vector<std::pair<std::string, std::size_t>> rows;  // in order of appearance
    };
    std::map<Line, Group> lines;
    for (const RuleChoice& c : r.rules) {
        Group& g = lines[lineOf(c)];
        g.cost += c.cost;
        ++g.count;
        const std::string text = row(c);
        auto it = std::ranges::find(g.rows, text, &std::pair<std::string, std::size_t>::first);
        if (it == g.rows.end())
            g.rows.emplace_back(text, 1);
        else
            ++it->second;
    }
    const std::size_t userLines = lines.size() - (lines.contains(Line{}) ? 1 : 0);
    std::cout << "rules (" << ruleSetName(rules) << ") for " << r.rules.size()
              << " varying instruction" << (r.rules.size() == 1 ? "" : "s") << " on " << userLines
              << " source line" << (userLines == 1 ? "" : "s") << ":\n";
    auto print = [](const std::string& where, const Group& g) {
        std::cout << "  " << where << ": " << g.count << " instruction" << (g.count == 1 ? "" : "s")
                  << ", cost " << g.cost << "\n";
        for (const auto& [text, count] : g.rows)
            std::cout << "    " << (count == 1 ? "" : std::to_string(count) + " x ") << text
                      << "\n";
    };
    for (const auto& [line, group] : lines)
        if (line.second != 0) print(line.first + ':' + std::to_string(line.second), group);
    if (const auto none = lines.find(Line{}); none != lines.end())
        print("(no line of the shader's: its input, flattened branches)", none->second);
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
    using Emit = Invocation::Emit;
    options.exportFunction = inv.emit != Emit::Kernel && !isSampled(options.kernel);
    options.glsl = inv.emit == Emit::Glsl || inv.emit == Emit::Fragment;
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
        if (inv.emit == Emit::Glsl) {
            bytes = result.glsl;
        } else if (inv.emit == Emit::Fragment) {
            bytes = fragmentShader(result);
        } else if (inv.assembly) {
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
