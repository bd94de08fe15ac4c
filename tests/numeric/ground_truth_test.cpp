// Ground truth is right: on programs whose Gaussian convolution has a closed form, the
// groundtruth kernel agrees with it within 4 of its own standard errors, the standard error
// shrinks as 1/sqrt(N), and runs are reproducible.
#include "lavapipe.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>

namespace {

using namespace blc;

double normalCdf(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

// A test program: GLSL of the entry function and the exact mean of its result when each
// component of the input is independently N(mean[i], sigma[i]^2).
struct ClosedForm {
    const char* name;
    unsigned dimensions;
    const char* glsl;
    double jump;  // the largest jump of the function (0: continuous)
    std::function<double(const double* mean, const double* sigma)> exact;
};

const std::vector<ClosedForm>& closedForms() {
    using std::exp;
    static const std::vector<ClosedForm> forms = {
        {"sin(a x + b)", 1, "float shade(float x) { return sin(3.0 * x + 0.5); }", 0.0,
         [](const double* m, const double* s) {
             return std::sin(3.0 * m[0] + 0.5) * exp(-4.5 * s[0] * s[0]);
         }},
        {"exp(c x)", 1, "float shade(float x) { return exp(0.7 * x); }", 0.0,
         [](const double* m, const double* s) { return exp(0.7 * m[0] + 0.245 * s[0] * s[0]); }},
        {"x^3 - 2x^2 + x", 1, "float shade(float x) { return x * x * x - 2.0 * x * x + x; }", 0.0,
         [](const double* m, const double* s) {
             const double v = s[0] * s[0];
             return m[0] * m[0] * m[0] + 3.0 * m[0] * v - 2.0 * (m[0] * m[0] + v) + m[0];
         }},
        {"step(t, x)", 1, "float shade(float x) { return step(0.25, x); }", 1.0,
         [](const double* m, const double* s) { return normalCdf((m[0] - 0.25) / s[0]); }},
        {"abs(x)", 1, "float shade(float x) { return abs(x); }", 0.0,
         [](const double* m, const double* s) {
             return s[0] * std::sqrt(2.0 / std::numbers::pi) *
                        exp(-0.5 * m[0] * m[0] / (s[0] * s[0])) +
                    m[0] * (1.0 - 2.0 * normalCdf(-m[0] / s[0]));
         }},
        {"sin(x) cos(2y)", 2, "float shade(vec2 p) { return sin(p.x) * cos(2.0 * p.y); }", 0.0,
         [](const double* m, const double* s) {
             return std::sin(m[0]) * exp(-0.5 * s[0] * s[0]) * std::cos(2.0 * m[1]) *
                    exp(-2.0 * s[1] * s[1]);
         }},
        {"step(x) step(y)", 2, "float shade(vec2 p) { return step(0.3, p.x) * step(-0.2, p.y); }",
         1.0,
         [](const double* m, const double* s) {
             return normalCdf((m[0] - 0.3) / s[0]) * normalCdf((m[1] + 0.2) / s[1]);
         }},
        {"x y + x^2", 2, "float shade(vec2 p) { return p.x * p.y + p.x * p.x; }", 0.0,
         [](const double* m, const double* s) { return m[0] * m[1] + m[0] * m[0] + s[0] * s[0]; }},
    };
    return forms;
}

// Inputs at every combination of a few means and standard deviations (the same in each
// dimension, but shifted so that the dimensions differ).
std::vector<float> inputsFor(unsigned dimensions, std::vector<std::vector<double>>* means,
                             std::vector<std::vector<double>>* sigmas) {
    std::vector<float> inputs;
    for (const double mean : {-1.3, 0.0, 0.4, 2.1})
        for (const double sigma : {0.05, 0.5, 1.5}) {
            std::vector<double> m;
            std::vector<double> s;
            for (unsigned d = 0; d < dimensions; ++d) {
                m.push_back(mean + 0.3 * d);
                s.push_back(sigma * (1.0 + 0.5 * d));
            }
            for (const double v : m) inputs.push_back(static_cast<float>(v));
            for (const double v : s) inputs.push_back(static_cast<float>(v * v));
            means->push_back(m);
            sigmas->push_back(s);
        }
    return inputs;
}

constexpr unsigned kSamples = 1000;

CompileOptions groundTruth() {
    CompileOptions options;
    options.kernel = Kernel::SampleMeanAndError;
    return options;
}

}  // namespace

TEST_CASE("ground truth agrees with closed-form Gaussian convolutions", "[lavapipe]") {
    for (const ClosedForm& form : closedForms()) {
        INFO(form.name);
        const CompileResult kernel = test::compileSourceOrFail(form.glsl, groundTruth());
        std::vector<std::vector<double>> means;
        std::vector<std::vector<double>> sigmas;
        const std::vector<float> inputs = inputsFor(form.dimensions, &means, &sigmas);
        const std::vector<float> values =
            test::evaluateOrFail(kernel, inputs, test::sampling(kSamples, 7));
        for (std::size_t i = 0; i < means.size(); ++i) {
            const double exact = form.exact(means[i].data(), sigmas[i].data());
            const double estimate = values[2 * i];
            const double error = values[2 * i + 1];
            INFO("mean " << means[i][0] << ", sigma " << sigmas[i][0] << ": estimate " << estimate
                         << " +- " << error << ", exact " << exact);
            // Beyond 4 standard errors: N samples cannot see probability below about 1/N (then
            // all agree and the sample error is 0), which moves the mean by up to jump/N; and
            // float rounding, a relative 1e-6 for the mean of 1000 floats.
            CHECK(std::abs(estimate - exact) <=
                  4.0 * error + form.jump / kSamples + 1e-5 * (1.0 + std::abs(exact)));
        }
    }
}

TEST_CASE("the standard error of ground truth shrinks as 1/sqrt(N)", "[lavapipe]") {
    const CompileResult kernel = test::compileSourceOrFail(closedForms()[0].glsl, groundTruth());
    std::vector<std::vector<double>> means;
    std::vector<std::vector<double>> sigmas;
    const std::vector<float> inputs = inputsFor(1, &means, &sigmas);
    auto meanError = [&](unsigned samples) {
        const std::vector<float> values =
            test::evaluateOrFail(kernel, inputs, test::sampling(samples, 3));
        double sum = 0.0;
        for (std::size_t i = 0; i < means.size(); ++i) sum += values[2 * i + 1];
        return sum / static_cast<double>(means.size());
    };
    // 16 times the samples: a quarter of the error. The sample deviation behind each error has a
    // relative spread of about 1/sqrt(2 * 100) = 7% at N = 100, less averaged over the points.
    const double ratio = meanError(100) / meanError(1600);
    CHECK(ratio == Approx(4.0).epsilon(0.15));
}

TEST_CASE("sampled kernels are reproducible and exact at zero variance", "[lavapipe]") {
    const char* glsl =
        "vec2 shade(vec2 p) { return vec2(sin(7.0 * p.x) * p.y, fract(p.x * p.y)); }";
    CompileOptions exact;
    exact.exactArithmetic = true;
    const CompileResult original = test::compileSourceOrFail(glsl, exact);
    exact.kernel = Kernel::SampleMean;
    const CompileResult supersample = test::compileSourceOrFail(glsl, exact);
    const std::vector<float> atMeans = {0.3F, 1.7F, 0.0F, 0.0F, -2.5F, 40.0F, 0.0F, 0.0F};
    const std::vector<float> spread = {0.3F, 1.7F, 0.2F, 0.1F, -2.5F, 40.0F, 4.0F, 4.0F};

    CHECK(test::evaluateOrFail(supersample, atMeans, test::sampling(16, 1)) ==
          test::evaluateOrFail(original, atMeans));
    const std::vector<float> first =
        test::evaluateOrFail(supersample, spread, test::sampling(16, 1));
    CHECK(test::evaluateOrFail(supersample, spread, test::sampling(16, 1)) == first);
    CHECK(test::evaluateOrFail(supersample, spread, test::sampling(16, 2)) != first);
}

TEST_CASE("sampled results are cached by content", "[lavapipe]") {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("blc_cache_test_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    const CompileResult kernel = test::compileSourceOrFail(closedForms()[0].glsl, groundTruth());
    const std::vector<float> inputs = {0.25F, 0.5F, -1.0F, 2.0F};
    auto run = [&](std::uint64_t seed) {
        EvalOptions options = test::sampling(64, seed);
        options.cacheDir = dir.string();
        return test::lavapipe().evaluate(kernel, inputs, options, {});
    };
    const Evaluation computed = run(1);
    const Evaluation reread = run(1);
    const Evaluation otherSeed = run(2);
    CHECK_FALSE(computed.fromCache);
    CHECK(reread.fromCache);
    CHECK(reread.values == computed.values);
    CHECK_FALSE(otherSeed.fromCache);
    CHECK(otherSeed.values != computed.values);
    std::filesystem::remove_all(dir);
}
