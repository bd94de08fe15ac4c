// blc bench: every method on every scene against ground truth, side by side in one run, and the
// report (results.csv, results.md, index.html with images, heatmaps and plots) in -o DIR.
#include "commands.hpp"
#include "output_file.hpp"

#include "blc/bench.hpp"
#include "blc/image.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace blc::cli {
namespace {

using Clock = std::chrono::steady_clock;

constexpr unsigned kTimedRuns = 7;
const unsigned kSupersampling[] = {2, 4, 8, 16, 32, 64};

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// "scene k of n, method (ETA)" on one line of a terminal; nothing when stderr is not one.
class Progress {
public:
    explicit Progress(std::size_t steps) : steps_(steps), terminal_(isatty(fileno(stderr)) != 0) {}
    void step(const std::string& scene, std::size_t index, std::size_t scenes,
              const std::string& what) {
        if (!terminal_) return;
        std::string eta;
        if (done_ > 0) {
            const double left = secondsSince(start_) / done_ * (steps_ - done_);
            eta = ", about " + std::to_string(static_cast<long>(left + 0.5)) + " s left";
        }
        std::fprintf(stderr, "\r\033[Kscene %zu of %zu (%s): %s%s", index + 1, scenes,
                     scene.c_str(), what.c_str(), eta.c_str());
        ++done_;
    }
    ~Progress() {
        if (terminal_) std::fprintf(stderr, "\r\033[K");
    }

private:
    std::size_t steps_;
    std::size_t done_ = 0;
    bool terminal_;
    Clock::time_point start_ = Clock::now();
};

struct Method {
    std::string name;
    Kernel kernel;
    unsigned spp;  // 1 for the original, the sample count for supersampling, else 0
    Variant rules;
    std::string variants;  // a directory of variant files, one per scene (blc tune's)
};

// The original, supersampling, then each --methods entry: a rule set, a variant file named by
// its file's stem, or a directory DIR/ of variant files named SCENE.json, named by the directory.
// Nothing after a diagnostic for a bad variant file.
std::optional<std::vector<Method>> methodsOf(const Invocation& inv,
                                             const DiagnosticConsumer& diagnostics) {
    std::vector<Method> methods = {{"original", Kernel::Point, 1, {}, ""}};
    for (const unsigned spp : kSupersampling)
        methods.push_back({"ss" + std::to_string(spp), Kernel::SampleMean, spp, {}, ""});
    for (const std::string& name : inv.methods) {
        if (const std::optional<RuleSet> rules = ruleSetFromName(name)) {
            methods.push_back({name, Kernel::Bandlimited, 0, {*rules, {}}, ""});
            continue;
        }
        if (name.ends_with('/')) {
            const std::filesystem::path dir(name);
            methods.push_back(
                {dir.parent_path().filename().string(), Kernel::Bandlimited, 0, {}, name});
            continue;
        }
        const std::optional<Variant> variant = readVariantFile(name, diagnostics);
        if (!variant) return std::nullopt;
        methods.push_back(
            {std::filesystem::path(name).stem().string(), Kernel::Bandlimited, 0, *variant, ""});
    }
    return methods;
}

// A file name for a method ("mc:16" -> "mc-16").
std::string fileName(std::string name) {
    for (char& c : name)
        if (c == ':') c = '-';
    return name;
}

class Bench {
public:
    Bench(const Invocation& inv, std::vector<Method> methods, Evaluator& evaluator,
          const DiagnosticConsumer& diagnostics)
        : inv_(inv),
          methods_(std::move(methods)),
          evaluator_(evaluator),
          diagnostics_(diagnostics) {}

    Status scene(const std::string& shader, std::size_t index, Progress& progress,
                 bench::SceneResult* out) {
        const std::string name = std::filesystem::path(shader).stem().string();
        const std::filesystem::path dir = std::filesystem::path(inv_.output) / name;
        std::filesystem::create_directories(dir);
        out->name = name;
        const std::vector<float> inputs = pixelInputs(inv_.width, inv_.height, inv_.sigma);

        progress.step(name, index, inv_.inputs.size(), "ground truth");
        CompileOptions options = inv_.options;
        options.kernel = Kernel::SampleMeanAndError;
        const CompileResult truthKernel = compileFile(shader, options, diagnostics_);
        if (truthKernel.status != Status::Ok) return truthKernel.status;
        if (!requirePixelPosition(truthKernel.entry, shader, "bench", diagnostics_))
            return Status::GlslError;
        EvalOptions truthOptions;
        truthOptions.samples = inv_.samples != 0 ? inv_.samples : 1000;
        truthOptions.cacheDir = inv_.cacheDir.empty()
                                    ? (std::filesystem::path(inv_.output) / "cache").string()
                                    : inv_.cacheDir;
        const ImageGroundTruth truth = imageGroundTruth(evaluator_, truthKernel, inputs, inv_.width,
                                                        inv_.height, truthOptions, diagnostics_);
        if (truth.status != Status::Ok) return truth.status;
        const Image& truthImage = truth.image;
        out->groundTruthError = truth.standardError;
        out->groundTruthImage = name + "/groundtruth.png";
        if (!writeImage((dir / "groundtruth.png").string(), truthImage, diagnostics_))
            return Status::UsageOrIo;

        for (const Method& method : methods_) {
            progress.step(name, index, inv_.inputs.size(), method.name);
            CompileOptions o = inv_.options;
            o.kernel = method.kernel;
            Variant rules = method.rules;
            if (!method.variants.empty()) {
                const std::optional<Variant> v = readVariantFile(
                    (std::filesystem::path(method.variants) / (name + ".json")).string(),
                    diagnostics_);
                if (!v) return Status::UsageOrIo;
                rules = *v;
            }
            o.rules = rules.rules;
            o.ruleAt = rules.at;
            const Clock::time_point start = Clock::now();
            const CompileResult kernel = compileFile(shader, o, diagnostics_);
            const double compileSeconds = secondsSince(start);
            if (kernel.status != Status::Ok) return kernel.status;
            EvalOptions e;
            e.samples = method.spp;
            e.timedRuns = kTimedRuns;
            const Evaluation run = evaluator_.evaluate(kernel, inputs, e, diagnostics_);
            if (run.status != Status::Ok) return run.status;
            const Image image = resultImage(run.values, kernel, inv_.width, inv_.height);
            const std::optional<ImageDifference> d = compareImages(image, truthImage, diagnostics_);
            if (!d) return Status::Internal;
            bench::MethodResult m;
            m.method = method.name;
            m.spp = method.spp;
            m.rms = d->rms;
            m.rms8 = d->rms8Bit;
            m.psnr = d->psnr;
            m.frameSeconds = run.medianSeconds;
            m.compileSeconds = compileSeconds;
            m.image = name + "/" + fileName(method.name) + ".png";
            m.heatmap = name + "/" + fileName(method.name) + "_error.png";
            if (!writeImage((std::filesystem::path(inv_.output) / m.image).string(), image,
                            diagnostics_) ||
                !writeImage((std::filesystem::path(inv_.output) / m.heatmap).string(),
                            errorHeatmap(image, truthImage, 0.25), diagnostics_))
                return Status::UsageOrIo;
            out->methods.push_back(m);
        }
        for (bench::MethodResult& m : out->methods)
            m.timeRatio = m.frameSeconds / out->methods.front().frameSeconds;
        bench::compare(*out);
        if (!writeOutput((dir / "plot.svg").string(), bench::errorTimePlot(*out) + "\n")) {
            diagnostics_(
                {Severity::Error, "", 0, 0, "cannot write " + (dir / "plot.svg").string()});
            return Status::UsageOrIo;
        }
        return Status::Ok;
    }

private:
    const Invocation& inv_;
    const std::vector<Method> methods_;
    Evaluator& evaluator_;
    const DiagnosticConsumer& diagnostics_;
};

}  // namespace

Status runBench(const Invocation& inv, const DiagnosticConsumer& diagnostics) {
    const std::optional<std::vector<Method>> methods = methodsOf(inv, diagnostics);
    if (!methods) return Status::UsageOrIo;
    EvaluatorOptions device;
    device.device = inv.device;
    std::unique_ptr<Evaluator> evaluator = Evaluator::open(device, diagnostics);
    if (!evaluator) return Status::Device;
    std::error_code error;
    std::filesystem::create_directories(inv.output, error);
    if (error) {
        diagnostics(
            {Severity::Error, "", 0, 0,
             "cannot create the report directory '" + inv.output + "': " + error.message()});
        return Status::UsageOrIo;
    }
    if (inv.kernels) {
        const Status status = runKernelFigure(inv, *evaluator, diagnostics);
        const Status closed = evaluator->close(diagnostics);
        return status != Status::Ok ? status : closed;
    }
    std::vector<bench::SceneResult> scenes;
    Status status = Status::Ok;
    {
        Progress progress(inv.inputs.size() * (1 + methods->size()));
        Bench bench(inv, *methods, *evaluator, diagnostics);
        for (std::size_t i = 0; i < inv.inputs.size() && status == Status::Ok; ++i) {
            scenes.emplace_back();
            status = bench.scene(inv.inputs[i], i, progress, &scenes.back());
        }
    }
    const Status closed = evaluator->close(diagnostics);
    if (status != Status::Ok) return status;
    if (closed != Status::Ok) return closed;

    bench::BenchSettings settings{inv.width, inv.height, inv.sigma,
                                  inv.samples != 0 ? inv.samples : 1000, evaluator->deviceName()};
    const std::filesystem::path dir(inv.output);
    const std::string markdown = bench::markdownReport(scenes, settings);
    for (const auto& [file, text] :
         {std::pair{"results.csv", bench::csvReport(scenes)}, std::pair{"results.md", markdown},
          std::pair{"index.html", bench::htmlReport(scenes, settings)}})
        if (!writeOutput((dir / file).string(), text)) {
            diagnostics(
                {Severity::Error, "", 0, 0, "cannot write '" + (dir / file).string() + "'"});
            return Status::UsageOrIo;
        }
    // The summary: the report's first table.
    std::cout << markdown.substr(0, markdown.find("\n\n", markdown.find("| variant")) + 1);
    return Status::Ok;
}

}  // namespace blc::cli
