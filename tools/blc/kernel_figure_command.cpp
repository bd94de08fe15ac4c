// blc bench --kernels: Li et al.'s supplement, figure 1. For exp(-x^2), exp(-2x^2) and sin(x^2)
// with X ~ N(m, sigma^2) and m over [-3, 3], E[f(X)] by quadrature and by Rule #1 with the
// truncated Gaussian (li20), the renormalised box and tent, and the Gaussian on the whole line
// (yb18); kernels.svg, kernels.md and kernels.csv in -o DIR.
#include "blc/output_file.hpp"
#include "commands.hpp"

#include "blc/bench.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>

namespace blc::cli {
namespace {

struct Function {
    const char* glsl;
    double (*f)(double);
};

const Function kFunctions[] = {
    {"exp(-(x * x))", [](double x) { return std::exp(-x * x); }},
    {"exp(-2.0 * (x * x))", [](double x) { return std::exp(-2.0 * x * x); }},
    {"sin(x * x)", [](double x) { return std::sin(x * x); }},
};
const char* const kSets[] = {"li20", "li20:box", "li20:tent", "yb18"};

}  // namespace

Status runKernelFigure(const Invocation& inv, Evaluator& evaluator,
                       const DiagnosticConsumer& diagnostics) {
    const double variance = static_cast<double>(inv.sigma) * inv.sigma;
    std::vector<double> means;
    for (int i = 0; i <= 120; ++i) means.push_back(-3.0 + 0.05 * i);
    std::vector<float> inputs;
    for (const double m : means)
        inputs.insert(inputs.end(), {static_cast<float>(m), static_cast<float>(variance)});
    std::vector<bench::KernelPanel> panels;
    for (const Function& function : kFunctions) {
        bench::KernelPanel panel{function.glsl, means, {}, {}};
        for (const double m : means)
            panel.exact.push_back(bench::gaussianExpectation(function.f, m, variance));
        for (const char* set : kSets) {
            CompileOptions options;
            options.kernel = Kernel::Bandlimited;
            options.rules = *ruleSetFromName(set);
            const std::string source =
                std::string("float shade(float x) { return ") + function.glsl + "; }\n";
            const CompileResult kernel =
                compileSource(source, "kernels.glsl", options, diagnostics);
            if (kernel.status != Status::Ok) return kernel.status;
            const Evaluation run = evaluator.evaluate(kernel, inputs, {}, diagnostics);
            if (run.status != Status::Ok) return run.status;
            bench::KernelCurve curve{set, {}};
            for (std::size_t i = 0; i < means.size(); ++i)
                curve.values.push_back(run.values[2 * i]);
            panel.curves.push_back(std::move(curve));
        }
        panels.push_back(std::move(panel));
    }
    const std::filesystem::path dir(inv.output);
    const std::string table = bench::kernelTable(panels, variance);
    for (const auto& [file, text] :
         {std::pair{"kernels.svg", bench::kernelPlot(panels, variance)},
          std::pair{"kernels.md", table}, std::pair{"kernels.csv", bench::kernelCsv(panels)}})
        if (!writeOutput((dir / file).string(), text, diagnostics)) return Status::UsageOrIo;
    std::cout << table;
    return Status::Ok;
}

}  // namespace blc::cli
