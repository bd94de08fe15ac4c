#include "lavapipe.hpp"

#include <catch2/catch.hpp>

#include <cmath>

namespace blc::test {
namespace {

struct Collected {
    std::string text;
    DiagnosticConsumer consumer() {
        return [this](const Diagnostic& d) { text += format(d) + "\n"; };
    }
};

}  // namespace

Evaluator& lavapipe() {
    static const std::unique_ptr<Evaluator> evaluator = [] {
        Collected messages;
        auto e = Evaluator::open({}, messages.consumer());
        if (!e) FAIL(messages.text);
        return e;
    }();
    return *evaluator;
}

CompileResult compileOrFail(const std::string& path, const CompileOptions& options) {
    Collected messages;
    CompileResult result = compileFile(path, options, messages.consumer());
    INFO(messages.text);
    REQUIRE(result.status == Status::Ok);
    return result;
}

CompileResult compileSourceOrFail(const std::string& source, const CompileOptions& options) {
    Collected messages;
    CompileResult result = compileSource(source, "test.glsl", options, messages.consumer());
    INFO(source << "\n" << messages.text);
    REQUIRE(result.status == Status::Ok);
    return result;
}

EvalOptions sampling(unsigned samples, std::uint64_t seed) {
    EvalOptions options;
    options.samples = samples;
    options.seed = seed;
    return options;
}

std::vector<float> evaluateOrFail(const CompileResult& kernel, std::span<const float> inputs,
                                  const EvalOptions& options) {
    Collected messages;
    Evaluation run = lavapipe().evaluate(kernel, inputs, options, messages.consumer());
    INFO(messages.text);
    REQUIRE(run.status == Status::Ok);
    REQUIRE(messages.text.empty());
    return std::move(run.values);
}

bool sameResult(float a, float b) { return a == b || (std::isnan(a) && std::isnan(b)); }

std::vector<float> spreadInputs(unsigned smoothed, unsigned other) {
    std::vector<float> inputs;
    for (int i = 0; i < 64; ++i) {
        for (unsigned k = 0; k < smoothed + other; ++k)
            inputs.push_back(0.37F * static_cast<float>(i) - 5.0F + 1.3F * static_cast<float>(k));
        for (unsigned k = 0; k < smoothed; ++k)
            inputs.push_back(
                static_cast<float>(std::pow(10.0, (i + 3 * static_cast<int>(k)) % 8 - 5)));
    }
    return inputs;
}

}  // namespace blc::test
