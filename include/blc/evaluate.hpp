// Evaluating compiled kernels on a Vulkan device (Mesa's lavapipe unless told otherwise): the
// original shader, supersampling and Monte Carlo ground truth, with timing.
#pragma once

#include "blc/compiler.hpp"
#include "blc/image.hpp"

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace blc {

enum class Mode {
    Original,     // the shader once, at the input's mean
    Supersample,  // the average of N samples of the shader, inputs drawn from N(mean, variance)
    GroundTruth,  // the same estimator with many samples, and its standard error
    Bandlimited,  // the band-limited variant: mean and variance propagated through the shader
};

std::optional<Mode> modeFromName(std::string_view name);  // "original", "supersample", ...
std::string_view modeName(Mode mode);
Kernel kernelFor(Mode mode);
unsigned defaultSamples(Mode mode);  // 16 for supersample, 1000 for ground truth

struct EvaluatorOptions {
    std::string device;  // a substring of the device's name; empty: lavapipe
    // Enable the Vulkan validation layer; any message it gives fails the evaluation. Defaults
    // to on when the environment variable BLC_VALIDATION is 1 (the test suite sets it).
    bool validation = validationFromEnvironment();
    static bool validationFromEnvironment();
};

struct EvalOptions {
    unsigned samples = 0;    // per point, for sampled kernels
    std::uint64_t seed = 1;  // of the sample sequence
    unsigned timedRuns = 0;  // warm dispatches to time (0: none, else at least 7 are sensible)
    // When set, results of sampled kernels are kept in this directory, keyed by a hash of the
    // kernel's SPIR-V, the inputs, the samples, the seed and the device, and read back instead
    // of computed again (unless timing is asked for).
    std::string cacheDir;
};

struct Evaluation {
    Status status = Status::Internal;
    // Per point, resultStride(entry, kernel) floats: the result, then its standard error for
    // ground truth or its variance for the band-limited variant.
    std::vector<float> values;
    std::vector<double> dispatchSeconds;  // each timed dispatch, in order
    double medianSeconds = 0.0;           // their median
    bool fromCache = false;               // read from EvalOptions::cacheDir, not computed
};

// One kernel for Evaluator::timeSideBySide.
struct TimedKernel {
    const CompileResult* kernel = nullptr;
    unsigned samples = 0;  // per point, for sampled kernels
};

class Evaluator {
public:
    // Opens the device; returns nothing after one diagnostic that says what is missing.
    static std::unique_ptr<Evaluator> open(const EvaluatorOptions& options,
                                           const DiagnosticConsumer& diagnostics);
    ~Evaluator();
    Evaluator(const Evaluator&) = delete;
    Evaluator& operator=(const Evaluator&) = delete;

    const std::string& deviceName() const;

    // Closes the device; with validation, a message left (an object not destroyed, say) is an
    // internal error.
    Status close(const DiagnosticConsumer& diagnostics);

    // Runs a compiled kernel over `inputs`: inputStride(entry) floats per point.
    Evaluation evaluate(const CompileResult& kernel, std::span<const float> inputs,
                        const EvalOptions& options, const DiagnosticConsumer& diagnostics);

    // Times kernels side by side over `inputs`: one untimed dispatch of each, then `rounds`
    // rounds of one timed dispatch of each in turn, so that a change in the machine's speed
    // while they run reaches them all alike. *medians: each kernel's median seconds.
    Status timeSideBySide(std::span<const TimedKernel> kernels, std::span<const float> inputs,
                          unsigned rounds, std::vector<double>* medians,
                          const DiagnosticConsumer& diagnostics);

private:
    struct Device;
    explicit Evaluator(std::unique_ptr<Device> device);
    std::unique_ptr<Device> device_;
};

// Whether the entry takes one vec2, the pixel position, as images need.
// The key under which EvalOptions::cacheDir keeps a result: a hash of the kernel's SPIR-V (so of
// the shader, its includes, its defines and the mode and rules it was compiled for), the inputs
// (image size and sigma), the samples and seed, the device's name and blc's version.
std::string cacheKey(const CompileResult& kernel, std::span<const float> inputs,
                     const EvalOptions& options, const std::string& device,
                     std::string_view blcVersion = version());

// Whether evaluate() would read this sampled kernel's results from options.cacheDir (an entry
// under its key exists) rather than run it; false without a cache directory.
bool isCached(const CompileResult& kernel, std::span<const float> inputs,
              const EvalOptions& options, const std::string& device);

bool takesPixelPosition(const EntrySignature& entry);
// The same, with a diagnostic at `shader` when not: "`what` (bench, tune) renders images: ...".
bool requirePixelPosition(const EntrySignature& entry, const std::string& shader,
                          const std::string& what, const DiagnosticConsumer& diagnostics);
// Inputs for an image: pixel (x, y) at p = (x + 0.5, y + 0.5), row 0 first, variance sigma² in
// both components.
std::vector<float> pixelInputs(unsigned width, unsigned height, float sigma);
// The values of an image evaluation as an image of the result's components, or of their
// standard errors (ground truth) or variances (band-limited).
Image resultImage(const std::vector<float>& values, const CompileResult& kernel, unsigned width,
                  unsigned height, bool standardErrors = false);

// Ground truth of an image (bench, tune): the mean per pixel, and the standard error of a pixel
// averaged over pixels and components, from a SampleMeanAndError kernel run over `inputs`
// (pixelInputs(width, height, sigma)).
struct ImageGroundTruth {
    Status status = Status::Internal;
    Image image;
    double standardError = 0.0;
};
ImageGroundTruth imageGroundTruth(Evaluator& evaluator, const CompileResult& kernel,
                                  std::span<const float> inputs, unsigned width, unsigned height,
                                  const EvalOptions& options,
                                  const DiagnosticConsumer& diagnostics);

}  // namespace blc
