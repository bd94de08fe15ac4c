// blc bench's measurements: every method on every scene against ground truth, side by side in
// one run, and the report written from them (include/blc/bench.hpp).
#include "blc/bench.hpp"
#include "blc/image.hpp"
#include "blc/output_file.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

namespace blc::bench {
namespace {

using Clock = std::chrono::steady_clock;

// Rounds of the methods' side-by-side timing (Evaluator::timeSideBySide).
constexpr unsigned kTimedRounds = 9;
const unsigned kSupersampling[] = {2, 4, 8, 16, 32, 64};

struct Method {
    std::string name;
    Kernel kernel;
    unsigned spp;  // 1 for the original, the sample count for supersampling, else 0
    Variant rules;
    std::string variants;  // a directory of variant files or shaders, one per scene
    std::string shader;    // a hand-written shader, measured as the original is
};

// The original, supersampling, then each method named: a rule set, a variant file or a
// hand-written shader named by its file's stem, or a directory DIR/ of variant files or shaders
// named SCENE.json or SCENE.glsl, named by the directory. Nothing after a diagnostic for a bad
// variant file or two methods of one name (their images would share a file).
std::optional<std::vector<Method>> methodsOf(const std::vector<std::string>& names,
                                             const DiagnosticConsumer& diagnostics) {
    std::vector<Method> methods = {{"original", Kernel::Point, 1, {}, "", ""}};
    for (const unsigned spp : kSupersampling)
        methods.push_back({"ss" + std::to_string(spp), Kernel::SampleMean, spp, {}, "", ""});
    for (const std::string& name : names) {
        if (const std::optional<RuleSet> rules = ruleSetFromName(name)) {
            methods.push_back({name, Kernel::BandlimitedMean, 0, {*rules, {}}, "", ""});
        } else if (name.ends_with('/')) {
            const std::filesystem::path dir(name);
            methods.push_back(
                {dir.parent_path().filename().string(), Kernel::BandlimitedMean, 0, {}, name, ""});
        } else if (name.ends_with(".glsl")) {
            // Missing, it would fail only after the original and supersampling were measured.
            if (!std::filesystem::is_regular_file(name)) {
                diagnostics({Severity::Error, "", 0, 0,
                             "--methods: cannot read the shader '" + name + "'"});
                return std::nullopt;
            }
            methods.push_back(
                {std::filesystem::path(name).stem().string(), Kernel::Point, 0, {}, "", name});
        } else {
            const std::optional<Variant> variant = readVariantFile(name, diagnostics);
            if (!variant) return std::nullopt;
            methods.push_back({std::filesystem::path(name).stem().string(), Kernel::BandlimitedMean,
                               0, *variant, "", ""});
        }
        const std::string& added = methods.back().name;
        const bool taken =
            added == "groundtruth" || std::any_of(methods.begin(), methods.end() - 1,
                                                  [&](const Method& m) { return m.name == added; });
        if (taken) {
            const std::string what = name == added ? "names '" + name + "'"
                                                   : "'" + name + "' is named '" + added + "', and";
            diagnostics({Severity::Error, "", 0, 0,
                         "--methods " + what +
                             " as another method, the original, supersampling (ssN) or ground "
                             "truth is: each method's images are named after it"});
            return std::nullopt;
        }
    }
    return methods;
}

std::string components(unsigned n) {
    return std::to_string(n) + (n == 1 ? " component" : " components");
}

// A file name for a method ("mc:16" -> "mc-16").
std::string fileName(std::string name) {
    for (char& c : name)
        if (c == ':') c = '-';
    return name;
}

}  // namespace

Status createReportDir(const std::string& dir, const DiagnosticConsumer& diagnostics) {
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    if (!error) return Status::Ok;
    diagnostics({Severity::Error, "", 0, 0,
                 "cannot create the report directory '" + dir + "': " + error.message()});
    return Status::UsageOrIo;
}

namespace {

// The error at which a scene's heat maps turn white: four times the most accurate method's
// rms_8bit, so that its errors show and the others' stand out, rounded up to 1, 2 or 5 times a
// power of ten; at most 1 (an error of the whole range).
double heatmapScale(const std::vector<MethodResult>& methods) {
    double best = 1.0;
    for (const MethodResult& m : methods)
        if (m.rms8 > 0.0) best = std::min(best, m.rms8);
    const double target = 4.0 * best;
    const double decade = std::pow(10.0, std::floor(std::log10(target)));
    for (const double step : {1.0, 2.0, 5.0})
        if (step * decade >= target) return std::min(step * decade, 1.0);
    return std::min(10.0 * decade, 1.0);
}

class Scenes {
public:
    Scenes(const BenchRun& run, std::vector<Method> methods, Evaluator& evaluator,
           const DiagnosticConsumer& diagnostics)
        : run_(run),
          methods_(std::move(methods)),
          evaluator_(evaluator),
          diagnostics_(diagnostics) {}

    Status measure(std::size_t index, SceneResult* out) {
        const std::string& shader = run_.shaders[index];
        const std::string name = std::filesystem::path(shader).stem().string();
        const std::filesystem::path report(run_.reportDir);
        const std::filesystem::path dir = report / name;
        std::filesystem::create_directories(dir);
        out->name = name;
        const std::vector<float> inputs = pixelInputs(run_.width, run_.height, run_.sigma);
        auto progress = [&](const std::string& step, double estimate, bool cached) {
            if (run_.progress) run_.progress({index, name, step, estimate, cached});
        };

        // The ground truth's kernel first, so that a scene that renders no image fails before
        // anything is measured; its samples last, so that its time can be told beforehand.
        CompileOptions options = run_.options;
        options.kernel = Kernel::SampleMeanAndError;
        const CompileResult truthKernel = compileFile(shader, options, diagnostics_);
        if (truthKernel.status != Status::Ok) return truthKernel.status;
        if (!requirePixelPosition(truthKernel.entry, shader, "bench", diagnostics_))
            return Status::GlslError;

        std::vector<Image> images;
        std::vector<CompileResult> kernels;
        for (const Method& method : methods_) {
            progress(method.name, 0.0, false);
            bench::MethodResult m;
            images.emplace_back();
            kernels.emplace_back();
            if (const Status s = measureMethod(method, shader, name, inputs, truthKernel, &m,
                                               &images.back(), &kernels.back());
                s != Status::Ok)
                return s;
            out->methods.push_back(m);
        }
        progress("timing", 0.0, false);
        std::vector<TimedKernel> timed;
        for (std::size_t i = 0; i < kernels.size(); ++i)
            timed.push_back({&kernels[i], out->methods[i].spp});
        std::vector<double> seconds;
        if (const Status s =
                evaluator_.timeSideBySide(timed, inputs, kTimedRounds, &seconds, diagnostics_);
            s != Status::Ok)
            return s;
        for (std::size_t i = 0; i < seconds.size(); ++i) out->methods[i].frameSeconds = seconds[i];

        EvalOptions truthOptions;
        truthOptions.samples = run_.groundTruthSamples;
        truthOptions.cacheDir = run_.cacheDir.empty() ? (report / "cache").string() : run_.cacheDir;
        const bool cached = isCached(truthKernel, inputs, truthOptions, evaluator_.deviceName());
        // Ground truth's samples cost about what supersampling's do: the largest count measured,
        // scaled.
        const unsigned most = kSupersampling[std::size(kSupersampling) - 1];
        const double estimate = cached ? 0.0
                                       : out->methods[std::size(kSupersampling)].frameSeconds *
                                             run_.groundTruthSamples / most;
        progress("ground truth", estimate, cached);
        const ImageGroundTruth truth = imageGroundTruth(evaluator_, truthKernel, inputs, run_.width,
                                                        run_.height, truthOptions, diagnostics_);
        if (truth.status != Status::Ok) return truth.status;
        out->groundTruthError = truth.standardError;
        out->groundTruthImage = name + "/groundtruth.png";
        if (!writeImage((dir / "groundtruth.png").string(), truth.image, diagnostics_))
            return Status::UsageOrIo;

        for (std::size_t i = 0; i < images.size(); ++i) {
            const std::optional<ImageDifference> d =
                compareImages(images[i], truth.image, diagnostics_);
            if (!d) return Status::Internal;
            out->methods[i].rms = d->rms;
            out->methods[i].rms8 = d->rms8Bit;
            out->methods[i].psnr = d->psnr;
        }
        out->heatmapScale = heatmapScale(out->methods);
        for (std::size_t i = 0; i < images.size(); ++i) {
            const MethodResult& m = out->methods[i];
            if (!writeImage((report / m.heatmap).string(),
                            errorHeatmap(images[i], truth.image, out->heatmapScale), diagnostics_))
                return Status::UsageOrIo;
            if (!m.changeMap.empty() &&
                !writeImage(
                    (report / m.changeMap).string(),
                    errorChangeHeatmap(images[i], images.front(), truth.image, out->heatmapScale),
                    diagnostics_))
                return Status::UsageOrIo;
        }
        for (bench::MethodResult& m : out->methods)
            m.timeRatio = m.frameSeconds / out->methods.front().frameSeconds;
        bench::compare(*out);
        return writeOutput((dir / "plot.svg").string(), bench::errorTimePlot(*out) + "\n",
                           diagnostics_)
                   ? Status::Ok
                   : Status::UsageOrIo;
    }

private:
    // Compiles and runs one method on one scene: its kernel, image and compile time.
    Status measureMethod(const Method& method, const std::string& shader, const std::string& name,
                         const std::vector<float>& inputs, const CompileResult& truthKernel,
                         MethodResult* m, Image* image, CompileResult* compiled) {
        CompileOptions o = run_.options;
        o.kernel = method.kernel;
        Variant rules = method.rules;
        std::string source = method.shader;
        if (!method.variants.empty()) {
            const std::filesystem::path dir(method.variants);
            if (std::filesystem::exists(dir / (name + ".glsl")) &&
                !std::filesystem::exists(dir / (name + ".json"))) {
                source = (dir / (name + ".glsl")).string();
                o.kernel = Kernel::Point;
            } else {
                const std::optional<Variant> v =
                    readVariantFile((dir / (name + ".json")).string(), diagnostics_);
                if (!v) return Status::UsageOrIo;
                rules = *v;
            }
        }
        o.rules = rules.rules;
        o.ruleAt = rules.at;
        const Clock::time_point start = Clock::now();
        *compiled = compileFile(source.empty() ? shader : source, o, diagnostics_);
        const CompileResult& kernel = *compiled;
        const double compileSeconds = std::chrono::duration<double>(Clock::now() - start).count();
        if (kernel.status != Status::Ok) return kernel.status;
        if (!source.empty()) {
            // A hand-written shader stands in for the scene: it must draw the same image.
            if (!requirePixelPosition(kernel.entry, source, "bench", diagnostics_))
                return Status::GlslError;
            if (kernel.entry.resultComponents != truthKernel.entry.resultComponents) {
                diagnostics_({Severity::Error, source, 0, 0,
                              "its entry returns " + components(kernel.entry.resultComponents) +
                                  " and the scene '" + name + "' " +
                                  components(truthKernel.entry.resultComponents) +
                                  ": a hand-written method must return what its scene returns"});
                return Status::GlslError;
            }
        }
        EvalOptions e;
        e.samples = method.spp;
        const Evaluation run = evaluator_.evaluate(kernel, inputs, e, diagnostics_);
        if (run.status != Status::Ok) return run.status;
        *image = resultImage(run.values, kernel, run_.width, run_.height);
        m->method = method.name;
        m->shader = source;
        m->spp = method.spp;
        m->compileSeconds = compileSeconds;
        m->image = name + "/" + fileName(method.name) + ".png";
        m->heatmap = name + "/" + fileName(method.name) + "_error.png";
        if (method.name != "original")
            m->changeMap = name + "/" + fileName(method.name) + "_change.png";
        const std::filesystem::path report(run_.reportDir);
        return writeImage((report / m->image).string(), *image, diagnostics_) ? Status::Ok
                                                                              : Status::UsageOrIo;
    }

    const BenchRun& run_;
    const std::vector<Method> methods_;
    Evaluator& evaluator_;
    const DiagnosticConsumer& diagnostics_;
};

}  // namespace

Status measureScenes(const BenchRun& run, Evaluator& evaluator, std::vector<SceneResult>* scenes,
                     const DiagnosticConsumer& diagnostics) {
    std::optional<std::vector<Method>> methods = methodsOf(run.methods, diagnostics);
    if (!methods) return Status::UsageOrIo;
    if (const Status s = createReportDir(run.reportDir, diagnostics); s != Status::Ok) return s;
    Scenes measured(run, std::move(*methods), evaluator, diagnostics);
    for (std::size_t i = 0; i < run.shaders.size(); ++i) {
        scenes->emplace_back();
        if (const Status s = measured.measure(i, &scenes->back()); s != Status::Ok) return s;
    }
    return Status::Ok;
}

Status writeReport(const std::vector<SceneResult>& scenes, const BenchSettings& settings,
                   const std::string& dir, std::string* markdown,
                   const DiagnosticConsumer& diagnostics) {
    *markdown = markdownReport(scenes, settings);
    const std::filesystem::path report(dir);
    for (const auto& [file, text] :
         {std::pair{"results.csv", csvReport(scenes)}, std::pair{"results.md", *markdown},
          std::pair{"index.html", htmlReport(scenes, settings)}})
        if (!writeOutput((report / file).string(), text, diagnostics)) return Status::UsageOrIo;
    return Status::Ok;
}

}  // namespace blc::bench
