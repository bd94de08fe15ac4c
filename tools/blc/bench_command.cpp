// blc bench: every method on every scene against ground truth, side by side in one run, and the
// report (results.csv, results.md, index.html with images, heatmaps and plots) in -o DIR. The
// measurements are the library's (include/blc/bench.hpp); this file shows progress and the
// summary.
#include "commands.hpp"

#include "blc/bench.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace blc::cli {
namespace {

using Clock = std::chrono::steady_clock;

// "scene k of n, method (ETA)" on one line of a terminal; nothing when stderr is not one.
class Progress {
public:
    Progress(std::size_t scenes, std::size_t steps)
        : scenes_(scenes), steps_(steps), terminal_(isatty(fileno(stderr)) != 0) {}
    void step(std::size_t index, const std::string& scene, const std::string& what) {
        if (!terminal_) return;
        std::string eta;
        if (done_ > 0) {
            const double seconds = std::chrono::duration<double>(Clock::now() - start_).count();
            const double left = seconds / done_ * (steps_ - done_);
            eta = ", about " + std::to_string(static_cast<long>(left + 0.5)) + " s left";
        }
        std::fprintf(stderr, "\r\033[Kscene %zu of %zu (%s): %s%s", index + 1, scenes_,
                     scene.c_str(), what.c_str(), eta.c_str());
        ++done_;
    }
    ~Progress() {
        if (terminal_) std::fprintf(stderr, "\r\033[K");
    }

private:
    std::size_t scenes_;
    std::size_t steps_;
    std::size_t done_ = 0;
    bool terminal_;
    Clock::time_point start_ = Clock::now();
};

}  // namespace

Status runBench(const Invocation& inv, const DiagnosticConsumer& diagnostics) {
    EvaluatorOptions device;
    device.device = inv.device;
    std::unique_ptr<Evaluator> evaluator = Evaluator::open(device, diagnostics);
    if (!evaluator) return Status::Device;
    if (inv.kernels) {
        Status status = bench::createReportDir(inv.output, diagnostics);
        if (status == Status::Ok) status = runKernelFigure(inv, *evaluator, diagnostics);
        const Status closed = evaluator->close(diagnostics);
        return status != Status::Ok ? status : closed;
    }
    bench::BenchRun run;
    run.shaders = inv.inputs;
    run.methods = inv.methods;
    run.reportDir = inv.output;
    run.options = inv.options;
    run.width = inv.width;
    run.height = inv.height;
    run.sigma = inv.sigma;
    run.groundTruthSamples = inv.samples != 0 ? inv.samples : 1000;
    run.cacheDir = inv.cacheDir;
    std::vector<bench::SceneResult> scenes;
    Status status = Status::Ok;
    {
        Progress progress(inv.inputs.size(), inv.inputs.size() * bench::stepsPerScene(run));
        run.progress = [&](std::size_t index, const std::string& scene, const std::string& step) {
            progress.step(index, scene, step);
        };
        status = bench::measureScenes(run, *evaluator, &scenes, diagnostics);
    }
    const Status closed = evaluator->close(diagnostics);
    if (status != Status::Ok) return status;
    if (closed != Status::Ok) return closed;

    const bench::BenchSettings settings{inv.width, inv.height, inv.sigma, run.groundTruthSamples,
                                        evaluator->deviceName()};
    std::string markdown;
    if (const Status s = bench::writeReport(scenes, settings, inv.output, &markdown, diagnostics);
        s != Status::Ok)
        return s;
    // The summary: the report's first table, and where the rest is.
    std::cout << markdown.substr(0, markdown.find("\n\n", markdown.find("| variant")) + 1)
              << "\nthe report: " << (std::filesystem::path(inv.output) / "index.html").string()
              << " (results.md, results.csv, images)\n";
    return Status::Ok;
}

}  // namespace blc::cli
