// blc tune: the per-line search for the cheapest variant of a scene (docs/tune.md); writes the
// chosen variant to -o and the front it was chosen from beside it, and prints the front.
#include "blc/output_file.hpp"
#include "commands.hpp"

#include "blc/tune.hpp"

#include <unistd.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

namespace blc::cli {
namespace {

// "tuned.json" -> "tuned.front.json".
std::string frontPath(const std::string& output) {
    const std::string stem =
        output.ends_with(".json") ? output.substr(0, output.size() - 5) : output;
    return stem + ".front.json";
}

std::string frontFileText(const std::string& shader, const TuneResult& result) {
    nlohmann::ordered_json members = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < result.front.size(); ++i) {
        const TunedVariant& m = result.front[i];
        members.push_back({{"chosen", i == result.chosen},
                           {"time", m.time},
                           {"model_time", m.modelTime},
                           {"error", m.error},
                           {"variant", nlohmann::ordered_json::parse(variantFileText(m.variant))}});
    }
    const nlohmann::ordered_json json = {{"blc_front", 1},
                                         {"shader", shader},
                                         {"original_error", result.originalError},
                                         {"ground_truth_error", result.truthError},
                                         {"lines", result.lines},
                                         {"tried", result.tried},
                                         {"non_finite", result.nonFinite},
                                         {"failed", result.failed},
                                         {"seconds", result.seconds},
                                         {"cost_model_r2", result.calibration},
                                         {"members", members}};
    return json.dump(2) + "\n";
}

}  // namespace

Status runTune(const Invocation& inv, const DiagnosticConsumer& diagnostics) {
    std::optional<Variant> start;  // --from
    if (!inv.from.empty()) {
        start = readVariantFile(inv.from, diagnostics);
        if (!start) return Status::UsageOrIo;
    }
    EvaluatorOptions device;
    device.device = inv.device;
    std::unique_ptr<Evaluator> evaluator = Evaluator::open(device, diagnostics);
    if (!evaluator) return Status::Device;
    TuneOptions options = inv.tune;
    options.width = inv.width;
    options.height = inv.height;
    options.sigma = inv.sigma;
    options.seed = inv.seed;
    options.cacheDir = inv.cacheDir;
    if (inv.samples != 0) options.truthSamples = inv.samples;
    options.start = start;
    if (isatty(fileno(stderr)) != 0)
        options.progress = [](const std::string& what) {
            std::fprintf(stderr, "\r\033[Ktune: %s", what.c_str());
        };
    const TuneResult result = tune(inv.inputs[0], inv.options, options, *evaluator, diagnostics);
    if (options.progress) std::fprintf(stderr, "\r\033[K");
    const Status closed = evaluator->close(diagnostics);
    if (result.status != Status::Ok) return result.status;
    if (closed != Status::Ok) return closed;

    const std::string front = frontPath(inv.output);
    if (!writeOutput(inv.output, variantFileText(result.front[result.chosen].variant),
                     diagnostics) ||
        !writeOutput(front, frontFileText(inv.inputs[0], result), diagnostics))
        return Status::UsageOrIo;
    std::printf("the front (%zu lines, %zu variants tried in %.0f s; the cost model's R^2 %.2f):\n",
                result.lines, result.tried, result.seconds, result.calibration);
    std::printf("  %-8s %-8s %-8s %s\n", "time", "model", "error", "lines off the first choice");
    for (std::size_t i = 0; i < result.front.size(); ++i) {
        const TunedVariant& m = result.front[i];
        std::printf("%c %-8.2f %-8.2f %-8.4f %zu%s\n", i == result.chosen ? '*' : ' ', m.time,
                    m.modelTime, m.error, m.variant.at.size(),
                    i == result.chosen ? "  (chosen)" : "");
    }
    std::printf("the original: error %.4f; ground truth's standard error %.4f\n",
                result.originalError, result.truthError);
    if (result.failed != 0)
        std::printf("%zu variants tried failed to compile (an internal error) and are left out\n",
                    result.failed);
    if (result.nonFinite != 0)
        std::printf("%zu variants tried had a NaN in the image and are left out\n",
                    result.nonFinite);
    std::printf("wrote %s and %s\n", inv.output.c_str(), front.c_str());
    return Status::Ok;
}

}  // namespace blc::cli
