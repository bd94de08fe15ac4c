// blc bench: every method on every scene against ground truth, side by side in one run, and the
// report (results.csv, results.md, index.html with images, heatmaps and plots) in -o DIR. The
// measurements are the library's (include/blc/bench.hpp); this file shows progress and the
// summary.
#include "commands.hpp"

#include "blc/bench.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace blc::cli {
namespace {

using Clock = std::chrono::steady_clock;

// "3 s", "2 min 5 s".
std::string duration(double seconds) {
    const long s = std::lround(std::max(seconds, 0.0));
    if (s < 1) return "under 1 s";  // "about 0 s" would read as done
    if (s < 120) return std::to_string(s) + " s";
    return std::to_string(s / 60) + " min " + std::to_string(s % 60) + " s";
}

// "about 3 s", or "under 1 s".
std::string about(double seconds) {
    const std::string d = duration(seconds);
    return d.starts_with("under") ? d : "about " + d;
}

// "scene k of n (name): step", rewritten in place on a terminal and one plain line per step
// elsewhere (a log keeps every step). Ground truth, most of a scene's time, says what it expects
// to take; from the second scene on, each line says what the whole run has left, at the pace of
// the scenes done.
class Progress {
public:
    explicit Progress(std::size_t scenes)
        : scenes_(scenes), terminal_(isatty(fileno(stderr)) != 0) {}
    void step(const bench::BenchStep& s) {
        std::string text = "scene " + std::to_string(s.scene + 1) + " of " +
                           std::to_string(scenes_) + " (" + s.sceneName + "): " + s.step;
        if (s.cached)
            text += " (from the cache)";
        else if (s.estimateSeconds > 0.0)
            text += " (" + about(s.estimateSeconds) + ")";
        if (s.scene > 0) {
            const double seconds = std::chrono::duration<double>(Clock::now() - start_).count();
            const double perScene = seconds / static_cast<double>(s.scene);
            text +=
                ", " + about(perScene * static_cast<double>(scenes_) - seconds) + " left in all";
        }
        if (terminal_)
            std::fprintf(stderr, "\r\033[K%s", text.c_str());
        else
            std::fprintf(stderr, "%s\n", text.c_str());
        std::fflush(stderr);
    }
    ~Progress() {
        if (terminal_) std::fprintf(stderr, "\r\033[K");
    }

private:
    std::size_t scenes_;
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
        Progress progress(inv.inputs.size());
        run.progress = [&](const bench::BenchStep& step) { progress.step(step); };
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
    // The summary: the report's first table and which set to use, and where the rest is.
    const std::size_t table = markdown.find("\n\n", markdown.find("| variant"));
    std::cout << markdown.substr(0, markdown.find("\n\n", table + 2) + 1)
              << "\nthe report: " << (std::filesystem::path(inv.output) / "index.html").string()
              << " (results.md, results.csv, images)\n";
    return Status::Ok;
}

}  // namespace blc::cli
