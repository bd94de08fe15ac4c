// The public evaluation API over the Vulkan harness in src/eval/.
#include "blc/evaluate.hpp"

#include "eval/compute_dispatch.hpp"
#include "eval/result_cache.hpp"
#include "eval/vulkan_device.hpp"
#include "numeric/gaussian_samples.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace blc {

struct Evaluator::Device {
    std::unique_ptr<eval::VulkanDevice> vulkan;
};

namespace {

// Reports each validation message as an error; true when there were none.
bool reportValidation(const std::vector<std::string>& messages,
                      const DiagnosticConsumer& diagnostics) {
    for (const std::string& m : messages)
        if (diagnostics) diagnostics({Severity::Error, "", 0, 0, "Vulkan validation: " + m});
    return messages.empty();
}

// lavapipe ends a shader's loops after 65,535 iterations in all (the loop limiter of its LLVM
// back end), silently: a sampled kernel therefore draws its samples in passes of at most that
// many, one dispatch each, every pass writing its own slice of the results.
constexpr unsigned kSamplesPerPass = 65535;

// The first sample of each of `passes` near-equal parts of `samples`, and `samples` last: part
// b holds the samples i with i * passes / samples == b, as numeric::gaussianOffsets's batches.
std::vector<unsigned> passStarts(unsigned samples, unsigned passes) {
    std::vector<unsigned> starts;
    for (unsigned b = 0; b <= passes; ++b)
        starts.push_back(static_cast<unsigned>((std::uint64_t{b} * samples + passes - 1) / passes));
    return starts;
}

// The passes' means combined per point and component: their average weighted by their samples
// (a sampled mean), or ground truth's mean of the batches' means followed by its standard error
// from their spread.
std::vector<float> combinedPasses(const std::vector<float>& slices,
                                  const std::vector<unsigned>& starts, std::size_t points,
                                  unsigned components, bool withError) {
    const std::size_t passes = starts.size() - 1;
    const std::size_t slice = slices.size() / passes;
    std::vector<float> values;
    values.reserve(points * components * (withError ? 2 : 1));
    std::vector<float> errors;
    for (std::size_t p = 0; p < points; ++p) {
        errors.clear();
        for (unsigned c = 0; c < components; ++c) {
            auto mean = [&](std::size_t b) {
                return double{slices[b * slice + p * components + c]};
            };
            double weighted = 0.0;
            double average = 0.0;
            for (std::size_t b = 0; b < passes; ++b) {
                weighted += mean(b) * (starts[b + 1] - starts[b]);
                average += mean(b);
            }
            average /= static_cast<double>(passes);
            double spread = 0.0;
            for (std::size_t b = 0; b < passes; ++b)
                spread += (mean(b) - average) * (mean(b) - average);
            const auto n = static_cast<double>(passes);
            values.push_back(static_cast<float>(withError ? average : weighted / starts.back()));
            if (withError)
                errors.push_back(
                    static_cast<float>(std::sqrt(spread / (n * std::max(n - 1.0, 1.0)))));
        }
        values.insert(values.end(), errors.begin(), errors.end());
    }
    return values;
}

// A kernel's dispatch over a set of points: the points padded to whole workgroups (which spares
// the kernel a bounds check) and, for a sampled kernel, its sample offsets and passes. Ground
// truth estimates its standard error from 16 independently randomized batches (more where a
// batch would exceed a pass), one pass each; a sampled mean is one randomization.
struct KernelDispatch {
    KernelDispatch(const CompileResult& kernel, std::span<const float> inputs,
                   const EvalOptions& options) {
        const unsigned stride = inputStride(kernel.entry);
        const std::size_t points = inputs.size() / stride;
        padded = (points + eval::kWorkgroupSize - 1) / eval::kWorkgroupSize * eval::kWorkgroupSize;
        paddedInputs.assign(padded * stride, 0.0F);
        std::copy(inputs.begin(), inputs.end(), paddedInputs.begin());
        if (!isSampled(kernel.kernel)) return;
        withError = kernel.kernel == Kernel::SampleMeanAndError;
        const unsigned minimumPasses = (options.samples + kSamplesPerPass - 1) / kSamplesPerPass;
        const unsigned batches =
            withError ? std::max(std::min(options.samples, 16U), minimumPasses) : 1;
        starts = passStarts(options.samples, withError ? batches : minimumPasses);
        offsets = numeric::gaussianOffsets(options.samples, smoothedComponents(kernel.entry),
                                           options.seed, batches);
    }

    // The request, pointing into this object.
    eval::DispatchRequest request(const CompileResult& kernel) const {
        eval::DispatchRequest r;
        r.spirv = kernel.spirv;
        r.inputs = paddedInputs;
        r.resultFloats = padded * resultStride(kernel.entry, kernel.kernel);
        r.offsets = offsets;
        if (!starts.empty()) {
            const unsigned components = kernel.entry.resultComponents;
            r.resultFloats = padded * components * (starts.size() - 1);
            for (std::size_t b = 0; b + 1 < starts.size(); ++b)
                r.passes.push_back({starts[b], starts[b + 1] - starts[b],
                                    static_cast<std::uint32_t>(b * padded * components)});
        }
        r.workgroups = static_cast<std::uint32_t>(padded / eval::kWorkgroupSize);
        return r;
    }

    std::size_t padded = 0;
    std::vector<float> paddedInputs;
    std::vector<float> offsets;
    std::vector<unsigned> starts;  // of the passes, and the samples last; empty: not sampled
    bool withError = false;
};

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace

std::optional<Mode> modeFromName(std::string_view name) {
    for (const Mode m : {Mode::Original, Mode::Supersample, Mode::GroundTruth, Mode::Bandlimited})
        if (name == modeName(m)) return m;
    return std::nullopt;
}

std::string_view modeName(Mode mode) {
    switch (mode) {
        case Mode::Original: return "original";
        case Mode::Supersample: return "supersample";
        case Mode::GroundTruth: return "groundtruth";
        case Mode::Bandlimited: return "bandlimited";
    }
    return "?";
}

Kernel kernelFor(Mode mode) {
    switch (mode) {
        case Mode::Original: return Kernel::Point;
        case Mode::Supersample: return Kernel::SampleMean;
        case Mode::GroundTruth: return Kernel::SampleMeanAndError;
        case Mode::Bandlimited: return Kernel::Bandlimited;
    }
    return Kernel::Point;
}

unsigned defaultSamples(Mode mode) {
    return mode == Mode::GroundTruth ? 1000 : mode == Mode::Supersample ? 16 : 1;
}

bool EvaluatorOptions::validationFromEnvironment() {
    const char* value = std::getenv("BLC_VALIDATION");
    return value != nullptr && std::strcmp(value, "1") == 0;
}

Evaluator::Evaluator(std::unique_ptr<Device> device) : device_(std::move(device)) {}
Evaluator::~Evaluator() = default;

std::unique_ptr<Evaluator> Evaluator::open(const EvaluatorOptions& options,
                                           const DiagnosticConsumer& diagnostics) {
    std::string error;
    auto device = std::make_unique<Device>();
    device->vulkan = eval::VulkanDevice::open({options.device, options.validation}, &error);
    if (!device->vulkan) {
        if (diagnostics) diagnostics({Severity::Error, "", 0, 0, error});
        return nullptr;
    }
    return std::unique_ptr<Evaluator>(new Evaluator(std::move(device)));
}

const std::string& Evaluator::deviceName() const { return device_->vulkan->name(); }

Status Evaluator::close(const DiagnosticConsumer& diagnostics) {
    return reportValidation(device_->vulkan->close(), diagnostics) ? Status::Ok : Status::Internal;
}

Evaluation Evaluator::evaluate(const CompileResult& kernel, std::span<const float> inputs,
                               const EvalOptions& options, const DiagnosticConsumer& consumer) {
    const DiagnosticConsumer diagnostics = consumer ? consumer : [](const Diagnostic&) {};
    Evaluation result;
    auto fail = [&](Status status, const std::string& message) {
        diagnostics({Severity::Error, "", 0, 0, message});
        result.status = status;
        return result;
    };
    if (kernel.status != Status::Ok || kernel.spirv.empty())
        return fail(Status::Internal, "evaluate() needs a successfully compiled kernel");
    const unsigned stride = inputStride(kernel.entry);
    if (inputs.size() % stride != 0)
        return fail(Status::Internal, "the inputs are not a whole number of points");
    const std::size_t points = inputs.size() / stride;
    const bool sampled = isSampled(kernel.kernel);
    if (sampled && options.samples == 0)
        return fail(Status::UsageOrIo, "a sampled kernel needs at least one sample per point");

    const unsigned resultFloats = resultStride(kernel.entry, kernel.kernel);
    const bool cached = sampled && !options.cacheDir.empty();
    std::string key;
    if (cached) {
        key = cacheKey(kernel, inputs, options, deviceName());
        if (options.timedRuns == 0)
            if (auto values = eval::loadCached(options.cacheDir, key, points * resultFloats)) {
                result.values = std::move(*values);
                result.fromCache = true;
                result.status = Status::Ok;
                return result;
            }
    }

    const KernelDispatch work(kernel, inputs, options);
    eval::DispatchRequest request = work.request(kernel);
    request.timedRuns = options.timedRuns;
    eval::DispatchResult run;
    std::string error;
    if (!eval::fitsDevice(*device_->vulkan, request, &error)) return fail(Status::UsageOrIo, error);
    const bool ran = eval::dispatch(*device_->vulkan, request, &run, &error);
    const bool valid = reportValidation(device_->vulkan->takeValidationMessages(), diagnostics);
    if (!ran) return fail(Status::Device, error);
    if (!valid) {
        result.status = Status::Internal;
        return result;
    }

    if (sampled)
        result.values = combinedPasses(run.results, work.starts, work.padded,
                                       kernel.entry.resultComponents, work.withError);
    else
        result.values = std::move(run.results);
    result.values.resize(points * resultFloats);
    result.dispatchSeconds = run.seconds;
    if (!run.seconds.empty()) result.medianSeconds = median(run.seconds);
    if (cached && !eval::storeCached(options.cacheDir, key, result.values))
        diagnostics({Severity::Warning, "", 0, 0,
                     "cannot store results in the cache directory '" + options.cacheDir + "'"});
    result.status = Status::Ok;
    return result;
}

Status Evaluator::timeSideBySide(std::span<const TimedKernel> kernels,
                                 std::span<const float> inputs, unsigned rounds,
                                 std::vector<double>* medians, const DiagnosticConsumer& consumer) {
    const DiagnosticConsumer diagnostics = consumer ? consumer : [](const Diagnostic&) {};
    auto fail = [&](Status status, const std::string& message) {
        diagnostics({Severity::Error, "", 0, 0, message});
        return status;
    };
    eval::VulkanDevice& device = *device_->vulkan;
    std::vector<std::unique_ptr<eval::PreparedDispatch>> prepared;
    std::string error;
    for (const TimedKernel& k : kernels) {
        if (k.kernel == nullptr || k.kernel->status != Status::Ok || k.kernel->spirv.empty() ||
            inputs.size() % inputStride(k.kernel->entry) != 0 ||
            (isSampled(k.kernel->kernel) && k.samples == 0))
            return fail(Status::Internal,
                        "timeSideBySide() needs successfully compiled kernels of these inputs, "
                        "with samples for the sampled ones");
        EvalOptions options;
        options.samples = k.samples;
        const KernelDispatch work(*k.kernel, inputs, options);
        const eval::DispatchRequest request = work.request(*k.kernel);
        if (!eval::fitsDevice(device, request, &error)) return fail(Status::UsageOrIo, error);
        prepared.push_back(eval::PreparedDispatch::prepare(device, request, true, &error));
        if (!prepared.back()) return fail(Status::Device, error);
    }
    // Round 0 is one untimed run of each: the driver may compile lazily.
    std::vector<std::vector<double>> seconds(kernels.size());
    for (unsigned round = 0; round <= rounds; ++round)
        for (std::size_t k = 0; k < prepared.size(); ++k) {
            double s = 0.0;
            if (!prepared[k]->run(&s, &error)) return fail(Status::Device, error);
            if (round > 0) seconds[k].push_back(s);
        }
    prepared.clear();
    if (!reportValidation(device.takeValidationMessages(), diagnostics)) return Status::Internal;
    medians->clear();
    for (const std::vector<double>& s : seconds) medians->push_back(median(s));
    return Status::Ok;
}

std::string cacheKey(const CompileResult& kernel, std::span<const float> inputs,
                     const EvalOptions& options, const std::string& device,
                     std::string_view blcVersion) {
    eval::ContentHash hash;
    hash.addValues(std::span<const std::uint32_t>(kernel.spirv));
    hash.addValues(inputs);
    const std::array<std::uint64_t, 2> sampling = {options.samples, options.seed};
    hash.addValues(std::span<const std::uint64_t>(sampling));
    hash.addString(device);
    hash.addString(std::string(blcVersion));
    return hash.hex();
}

bool isCached(const CompileResult& kernel, std::span<const float> inputs,
              const EvalOptions& options, const std::string& device) {
    return isSampled(kernel.kernel) && !options.cacheDir.empty() &&
           eval::hasCached(options.cacheDir, cacheKey(kernel, inputs, options, device));
}

bool takesPixelPosition(const EntrySignature& entry) {
    return entry.parameterComponents.size() == 1 && entry.parameterComponents[0] == 2;
}

bool requirePixelPosition(const EntrySignature& entry, const std::string& shader,
                          const std::string& what, const DiagnosticConsumer& diagnostics) {
    if (takesPixelPosition(entry)) return true;
    diagnostics({Severity::Error, shader, 0, 0,
                 what + " renders images: the entry must take one vec2, the pixel position, " +
                     "such as 'vec3 " + entry.name + "(vec2 p)'"});
    return false;
}

std::vector<float> pixelInputs(unsigned width, unsigned height, float sigma) {
    std::vector<float> inputs;
    inputs.reserve(std::size_t{width} * height * 4);
    const float variance = sigma * sigma;
    for (unsigned y = 0; y < height; ++y)
        for (unsigned x = 0; x < width; ++x)
            inputs.insert(inputs.end(), {static_cast<float>(x) + 0.5F, static_cast<float>(y) + 0.5F,
                                         variance, variance});
    return inputs;
}

Image resultImage(const std::vector<float>& values, const CompileResult& kernel, unsigned width,
                  unsigned height, bool standardErrors) {
    const unsigned components = kernel.entry.resultComponents;
    const unsigned stride = resultStride(kernel.entry, kernel.kernel);
    const unsigned first = standardErrors ? components : 0;
    Image image{width, height, components, {}};
    image.pixels.reserve(std::size_t{width} * height * components);
    for (std::size_t p = 0; p < std::size_t{width} * height; ++p)
        for (unsigned c = 0; c < components; ++c)
            image.pixels.push_back(values.at(p * stride + first + c));
    return image;
}

ImageGroundTruth imageGroundTruth(Evaluator& evaluator, const CompileResult& kernel,
                                  std::span<const float> inputs, unsigned width, unsigned height,
                                  const EvalOptions& options,
                                  const DiagnosticConsumer& diagnostics) {
    ImageGroundTruth truth;
    const Evaluation run = evaluator.evaluate(kernel, inputs, options, diagnostics);
    truth.status = run.status;
    if (run.status != Status::Ok) return truth;
    truth.image = resultImage(run.values, kernel, width, height);
    const Image errors = resultImage(run.values, kernel, width, height, true);
    double sum = 0.0;
    for (const float e : errors.pixels) sum += e;
    truth.standardError = sum / static_cast<double>(errors.pixels.size());
    return truth;
}

}  // namespace blc
