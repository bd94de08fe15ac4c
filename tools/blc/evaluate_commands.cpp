// blc render and blc eval: compile the shader for a mode and run it on the Vulkan device.
#include "commands.hpp"

#include "blc/image.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace blc::cli {
namespace {

struct Prepared {
    CompileResult kernel;
    std::unique_ptr<Evaluator> evaluator;
};

// Compiles the kernel of the invocation's mode and opens the device.
Status prepare(const Invocation& inv, const DiagnosticConsumer& diagnostics, Prepared* out) {
    CompileOptions options;
    if (!optionsWithVariant(inv, &options, diagnostics)) return Status::UsageOrIo;
    options.kernel = kernelFor(inv.mode);
    out->kernel = compileFile(inv.inputs[0], options, diagnostics);
    if (out->kernel.status != Status::Ok) return out->kernel.status;
    EvaluatorOptions device;
    device.device = inv.device;
    out->evaluator = Evaluator::open(device, diagnostics);
    return out->evaluator ? Status::Ok : Status::Device;
}

EvalOptions evalOptions(const Invocation& inv) {
    EvalOptions options;
    options.samples = inv.samples != 0 ? inv.samples : defaultSamples(inv.mode);
    options.seed = inv.seed;
    options.timedRuns = inv.time ? 7 : 0;
    options.cacheDir = inv.cacheDir;
    return options;
}

std::string glslSignature(const EntrySignature& entry) {
    auto type = [](unsigned n) {
        return n == 1 ? std::string("float") : "vec" + std::to_string(n);
    };
    std::string text = type(entry.resultComponents) + ' ' + entry.name + '(';
    for (std::size_t p = 0; p < entry.parameterComponents.size(); ++p)
        text += (p ? ", " : "") + type(entry.parameterComponents[p]);
    return text + ')';
}

// Points from `in`, one per line: the means, then the smoothed parameters' variances. Blank lines
// are skipped. Returns false after reporting every malformed line.
bool readPoints(std::istream& in, const EntrySignature& entry, std::vector<float>* points,
                const DiagnosticConsumer& diagnostics) {
    const unsigned stride = inputStride(entry);
    const unsigned variances = smoothedComponents(entry);
    bool ok = true;
    std::string line;
    for (unsigned number = 1; std::getline(in, line); ++number) {
        std::istringstream fields(line);
        std::vector<float> values;
        std::string field;
        bool numeric = true;
        std::string beyond;  // a finite number that float cannot hold (it would read as inf)
        while (fields >> field) {
            char* end = nullptr;
            errno = 0;
            const float v = std::strtof(field.c_str(), &end);
            numeric = numeric && end == field.c_str() + field.size();
            if (errno == ERANGE && std::isinf(v) && beyond.empty()) beyond = field;
            values.push_back(v);
        }
        if (values.empty()) continue;
        std::string problem;
        if (!numeric)
            problem = "not a number in '" + line + "'";
        else if (!beyond.empty())
            problem = "'" + beyond + "' is beyond float's range (3.4e38); write inf for infinity";
        else if (values.size() != stride)
            problem = "expected " + std::to_string(stride) + " numbers (" +
                      std::to_string(stride - variances) + " means, then " +
                      std::to_string(variances) + " variances, for " + glslSignature(entry) +
                      "), found " + std::to_string(values.size());
        else if (std::any_of(values.end() - variances, values.end(),
                             [](float v) { return !(v >= 0.0F); }))
            problem = "a variance is negative or not a number";
        if (!problem.empty()) {
            diagnostics({Severity::Error, "<stdin>", number, 0, problem});
            ok = false;
            continue;
        }
        points->insert(points->end(), values.begin(), values.end());
    }
    return ok;
}

// PNG and EXR readers take two channels for grey and alpha: red and green get a zero blue.
Image withBlueChannel(const Image& image) {
    Image rgb{image.width, image.height, 3, {}};
    for (std::size_t i = 0; i < image.pixels.size(); i += 2)
        rgb.pixels.insert(rgb.pixels.end(), {image.pixels[i], image.pixels[i + 1], 0.0F});
    return rgb;
}

Status render(const Invocation& inv, Prepared& prepared, const DiagnosticConsumer& diagnostics) {
    const EntrySignature& entry = prepared.kernel.entry;
    if (!takesPixelPosition(entry)) {
        diagnostics({Severity::Error, inv.inputs[0], 0, 0,
                     "render needs an entry function of one vec2, the pixel position, such as "
                     "'vec3 " +
                         entry.name + "(vec2 p)'; this one is '" + glslSignature(entry) +
                         "' (use eval for other inputs)"});
        return Status::GlslError;
    }
    const std::vector<float> inputs = pixelInputs(inv.width, inv.height, inv.sigma);
    const Evaluation run =
        prepared.evaluator->evaluate(prepared.kernel, inputs, evalOptions(inv), diagnostics);
    if (run.status != Status::Ok) return run.status;

    Image image = resultImage(run.values, prepared.kernel, inv.width, inv.height);
    if (entry.resultComponents == 2) image = withBlueChannel(image);
    Image errors;
    if (inv.mode == Mode::GroundTruth) {
        errors = resultImage(run.values, prepared.kernel, inv.width, inv.height, true);
        if (entry.resultComponents == 2) errors = withBlueChannel(errors);
    }
    // Both images or neither: the error image first, removed again if the image fails.
    if (!inv.errorImage.empty() && !writeImage(inv.errorImage, errors, diagnostics))
        return Status::UsageOrIo;
    if (!writeImage(inv.output, image, diagnostics)) {
        if (!inv.errorImage.empty()) std::filesystem::remove(inv.errorImage);
        return Status::UsageOrIo;
    }
    if (inv.mode == Mode::GroundTruth) {
        double sum = 0.0;
        for (const float e : errors.pixels) sum += e;
        std::printf("standard error: mean %.3g, max %.3g (per pixel and channel, %u samples%s)\n",
                    sum / static_cast<double>(errors.pixels.size()),
                    *std::max_element(errors.pixels.begin(), errors.pixels.end()),
                    evalOptions(inv).samples, run.fromCache ? ", from the cache" : "");
    }
    if (inv.time)
        std::printf(
            "time: %.3f ms per frame, %.2f ns per pixel (%s, median of %zu warm "
            "dispatches on %s)\n",
            run.medianSeconds * 1e3,
            run.medianSeconds * 1e9 / (static_cast<double>(inv.width) * inv.height),
            std::string(modeName(inv.mode)).c_str(), run.dispatchSeconds.size(),
            prepared.evaluator->deviceName().c_str());
    return Status::Ok;
}

Status eval(const Invocation& inv, Prepared& prepared, const DiagnosticConsumer& diagnostics) {
    std::vector<float> points;
    if (!readPoints(std::cin, prepared.kernel.entry, &points, diagnostics))
        return Status::UsageOrIo;
    const unsigned stride = resultStride(prepared.kernel.entry, prepared.kernel.kernel);
    if (points.empty()) return Status::Ok;
    const Evaluation run =
        prepared.evaluator->evaluate(prepared.kernel, points, evalOptions(inv), diagnostics);
    if (run.status != Status::Ok) return run.status;
    for (std::size_t i = 0; i < run.values.size(); ++i)
        std::printf("%.9g%c", static_cast<double>(run.values[i]),
                    (i + 1) % stride == 0 ? '\n' : ' ');
    return Status::Ok;
}

// Runs `command` between opening the device and closing it, which may still find a problem.
template <typename Command>
Status withDevice(const Invocation& inv, const DiagnosticConsumer& diagnostics, Command command) {
    Prepared prepared;
    if (const Status s = prepare(inv, diagnostics, &prepared); s != Status::Ok) return s;
    const Status status = command(inv, prepared, diagnostics);
    const Status closed = prepared.evaluator->close(diagnostics);
    return status != Status::Ok ? status : closed;
}

}  // namespace

Status runRender(const Invocation& inv, const DiagnosticConsumer& diagnostics) {
    return withDevice(inv, diagnostics, render);
}

Status runEval(const Invocation& inv, const DiagnosticConsumer& diagnostics) {
    return withDevice(inv, diagnostics, eval);
}

}  // namespace blc::cli
