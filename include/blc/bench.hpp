// Measuring the speed/accuracy trade (blc bench): the comparisons a user of a band-limited
// variant asks for against supersampling's measured error-versus-time curve (the error
// supersampling reaches in the same time, the samples and time it needs for the same error, the
// Pareto front of all methods), what is measured per scene and method, and the report files
// written from it: results.csv, results.md and index.html with an SVG plot per scene.
#pragma once

#include "blc/compiler.hpp"
#include "blc/evaluate.hpp"

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace blc::bench {

// One point of supersampling's curve: samples per pixel (the original shader counts as 1), time
// relative to the original, error against ground truth.
struct CurvePoint {
    double spp = 1;
    double time = 1;
    double error = 0;
};

struct EqualTime {
    std::size_t point = 0;    // the curve point whose time is closest (in ratio) to the variant's
    double errorRatio = 0.0;  // its error over the variant's: above 1, the variant wins
};
// `curve` sorted by spp, not empty.
EqualTime equalTime(const std::vector<CurvePoint>& curve, double time, double error);

struct EqualError {
    // Whether supersampling reaches the error within the measured curve; if not, `spp` and
    // `time` are the curve's last point, which is still worse (a bound: "more than").
    bool reached = false;
    // Whether even the fewest samples measured do at least as well (the variant is no better
    // than the first point).
    bool belowCurve = false;
    double spp = 0.0;      // interpolated linearly in (log spp, log error) between measured points
    double time = 0.0;     // interpolated linearly in (log spp, log time) at that spp
    double speedup = 0.0;  // time / the variant's time
};
EqualError equalError(const std::vector<CurvePoint>& curve, double error, double variantTime);

// Indices of the (time, error) points that no other point beats in both (ties keep both).
std::vector<std::size_t> paretoFront(const std::vector<std::pair<double, double>>& points);

struct MethodResult {
    std::string method;  // "original", "ss4", a rule set ("blc", "mc:16"), a file's stem
    std::string shader;  // a hand-written method's shader, measured as it is; else ""
    unsigned spp = 0;    // samples per pixel for the original (1) and supersampling, else 0
    double rms = 0.0;
    double rms8 = 0.0;  // the error the comparisons use
    double psnr = 0.0;
    double frameSeconds = 0.0;
    double timeRatio = 0.0;  // frame time over the original's, from the same run
    double compileSeconds = 0.0;
    std::string image;    // relative to the report directory
    std::string heatmap;  // relative to the report directory
    // Its error minus the original's per pixel (errorChangeHeatmap), relative to the report
    // directory; "" for the original.
    std::string changeMap;
    bool pareto = false;
    bool supersampling() const { return spp != 0; }
};

// A band-limited variant against supersampling.
struct VariantComparison {
    std::size_t method = 0;  // index into SceneResult::methods
    EqualTime equalTime;     // its `point` is an index into the supersampling curve
    EqualError equalError;
};

struct SceneResult {
    std::string name;
    std::string groundTruthImage;
    double groundTruthError = 0.0;  // the mean standard error of ground truth per pixel
    double heatmapScale = 0.25;     // the error at which its methods' heat maps are white
    std::vector<MethodResult> methods;
    std::vector<std::size_t> curve;  // the supersampling methods, by spp (original first)
    std::vector<VariantComparison> variants;
};

struct BenchSettings {
    unsigned width = 0;
    unsigned height = 0;
    double sigma = 0.0;
    unsigned groundTruthSamples = 0;
    std::string device;
};

// Fills the Pareto marks, the curve and the comparisons of each variant.
void compare(SceneResult& scene);

// The best variant of a scene at equal time (the highest error ratio of supersampling) and at
// equal error (the highest speed-up), and the most accurate; null where it has no variant.
struct SceneWinners {
    const VariantComparison* equalTime = nullptr;
    const VariantComparison* equalError = nullptr;
    const VariantComparison* accurate = nullptr;
};
SceneWinners sceneWinners(const SceneResult& scene);

// Each file's text.
std::string csvReport(const std::vector<SceneResult>& scenes);
std::string markdownReport(const std::vector<SceneResult>& scenes, const BenchSettings& settings);
std::string htmlReport(const std::vector<SceneResult>& scenes, const BenchSettings& settings);

// One step of a bench run, as BenchRun::progress is told of it.
struct BenchStep {
    std::size_t scene = 0;  // index into BenchRun::shaders
    std::string sceneName;
    std::string step;  // a method's name, "timing" (all of them side by side) or "ground truth"
    // Ground truth's expected seconds, from the 64-sample supersampling's frame time measured
    // just before; 0 for other steps and where ground truth comes from the cache.
    double estimateSeconds = 0.0;
    bool cached = false;  // ground truth read from the cache
};

// What one run of blc bench measures, and where its report goes.
struct BenchRun {
    std::vector<std::string> shaders;  // the scenes
    // Rule sets, variant files (.json), hand-written shaders (.glsl, compiled as the original
    // is), or DIR/ holding SCENE.json or SCENE.glsl per scene.
    std::vector<std::string> methods = {"blc"};
    std::string reportDir;
    CompileOptions options;  // -I, -D, --entry, --exact, --fallback
    unsigned width = 480;
    unsigned height = 320;
    float sigma = 0.5F;
    unsigned groundTruthSamples = 1000;
    std::string cacheDir;  // where ground truth is cached; "" for reportDir/cache
    // Told before each step of each scene: each method's name, "timing", then "ground truth".
    std::function<void(const BenchStep& step)> progress;
};

// The original, supersampling at 2 to 64 samples and each of run.methods on every scene against
// ground truth, side by side in one run: each scene's images, heat maps and plot under
// run.reportDir, and its results in *scenes. The first failure's status after a diagnostic.
Status measureScenes(const BenchRun& run, Evaluator& evaluator, std::vector<SceneResult>* scenes,
                     const DiagnosticConsumer& diagnostics);

// `dir` and the folders above it, made if missing; UsageOrIo after a diagnostic.
Status createReportDir(const std::string& dir, const DiagnosticConsumer& diagnostics);

// results.csv, results.md and index.html in `dir`; *markdown is results.md's text.
Status writeReport(const std::vector<SceneResult>& scenes, const BenchSettings& settings,
                   const std::string& dir, std::string* markdown,
                   const DiagnosticConsumer& diagnostics);

// The error-versus-time plot of one scene as an SVG element, titled with its name: supersampling
// as a curve, the variants as points in their colours, a legend, errors on a logarithmic axis
// and ground truth's standard error as a dashed line.
std::string errorTimePlot(const SceneResult& scene);

// A method's colour in every plot and report: supersampling (and the original, its first point)
// and the known rule sets have their own, any other name one of a second palette chosen by a
// hash of the name, so that one name has one colour in every report (two other names may share
// one).
std::string methodColour(const std::string& method);

// Round ticks for a logarithmic axis over [low, high]: 1, 2 and 5 times the powers of ten within
// it, or every whole multiple of the decade where that gives fewer than three.
std::vector<double> logTicks(double low, double high);

// The clamped-domain kernels on the three functions of Li et al.'s supplement, figure 1: E[f(X)]
// for X ~ N(m, v) over a range of means, exactly (quadrature) and by each rule set.
struct KernelCurve {
    std::string label;           // the rule set
    std::vector<double> values;  // per mean
};
struct KernelPanel {
    std::string function;  // GLSL, e.g. "exp(-(x * x))"
    std::vector<double> means;
    std::vector<double> exact;
    std::vector<KernelCurve> curves;
};
// E[f(X)] for X ~ N(m, v) by composite Gauss-Legendre quadrature over m +- 12 sd, in double.
double gaussianExpectation(double (*f)(double), double m, double v);
// The largest |curve - exact| over the means.
double largestError(const KernelPanel& panel, const KernelCurve& curve);
// One plot per function, side by side: the exact curve and each rule set's.
std::string kernelPlot(const std::vector<KernelPanel>& panels, double variance);
// A table of the largest errors, a row per function and a column per rule set.
std::string kernelTable(const std::vector<KernelPanel>& panels, double variance);
// function,m,exact,then one column per rule set.
std::string kernelCsv(const std::vector<KernelPanel>& panels);

}  // namespace blc::bench
