// Ground truth is right: on programs whose Gaussian convolution has a closed form, the
// groundtruth kernel agrees with it within 5 of its own standard errors, its error and standard
// error shrink at least as 1/sqrt(N), runs are reproducible, and every sample drawn counts.
#include "lavapipe.hpp"
#include "numeric/gaussian_samples.hpp"
#include "quadrature.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>

namespace {

using namespace blc;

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
         [](const double* m, const double* s) { return test::normalCdf((m[0] - 0.25) / s[0]); }},
        {"abs(x)", 1, "float shade(float x) { return abs(x); }", 0.0,
         [](const double* m, const double* s) {
             return s[0] * std::sqrt(2.0 / std::numbers::pi) *
                        exp(-0.5 * m[0] * m[0] / (s[0] * s[0])) +
                    m[0] * (1.0 - 2.0 * test::normalCdf(-m[0] / s[0]));
         }},
        {"sin(x) cos(2y)", 2, "float shade(vec2 p) { return sin(p.x) * cos(2.0 * p.y); }", 0.0,
         [](const double* m, const double* s) {
             return std::sin(m[0]) * exp(-0.5 * s[0] * s[0]) * std::cos(2.0 * m[1]) *
                    exp(-2.0 * s[1] * s[1]);
         }},
        {"step(x) step(y)", 2, "float shade(vec2 p) { return step(0.3, p.x) * step(-0.2, p.y); }",
         1.0,
         [](const double* m, const double* s) {
             return test::normalCdf((m[0] - 0.3) / s[0]) * test::normalCdf((m[1] + 0.2) / s[1]);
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
            // The standard error comes from 16 independent batches: beyond 5 of them, a
            // t-distributed error with 15 degrees of freedom falls in 2e-4 of cases. Where all
            // samples agree the standard error is 0, though N samples miss a probability p with
            // chance exp(-N p), 0.7% for p = 5/N: allow a jump's worth of 5/N. Float rounding
            // adds a relative 1e-6.
            CHECK(std::abs(estimate - exact) <=
                  5.0 * error + 5.0 * form.jump / kSamples + 1e-5 * (1.0 + std::abs(exact)));
        }
    }
}

TEST_CASE("the error of ground truth and its estimate shrink at least as 1/sqrt(N)", "[lavapipe]") {
    const ClosedForm& form = closedForms()[0];
    const CompileResult kernel = test::compileSourceOrFail(form.glsl, groundTruth());
    std::vector<std::vector<double>> means;
    std::vector<std::vector<double>> sigmas;
    const std::vector<float> inputs = inputsFor(1, &means, &sigmas);
    // The RMS over the points of the actual error and of the reported standard error.
    auto errors = [&](unsigned samples) {
        const std::vector<float> values =
            test::evaluateOrFail(kernel, inputs, test::sampling(samples, 3));
        double actual = 0.0;
        double reported = 0.0;
        for (std::size_t i = 0; i < means.size(); ++i) {
            const double e = values[2 * i] - form.exact(means[i].data(), sigmas[i].data());
            actual += e * e;
            reported += values[2 * i + 1] * values[2 * i + 1];
        }
        const auto n = static_cast<double>(means.size());
        return std::pair(std::sqrt(actual / n), std::sqrt(reported / n));
    };
    const auto [actual100, reported100] = errors(100);
    const auto [actual1600, reported1600] = errors(1600);
    INFO("N = 100: error " << actual100 << ", standard error " << reported100);
    INFO("N = 1600: error " << actual1600 << ", standard error " << reported1600);
    // 16 times the samples: a quarter of the error at least (a quasi-random sequence does
    // better). The margin allows for the spread of a 16-batch estimate.
    CHECK(actual1600 <= actual100 / 3.0);
    CHECK(reported1600 <= reported100 / 3.0);
}

TEST_CASE("the standard error is the spread of independent estimates", "[lavapipe]") {
    // 64 seeds give independent estimates at each point (each seed shifts every batch's
    // quasi-random points anew). With an unbiased estimate of error sigma, the mean square error
    // over the seeds is sigma^2 chi2(64) / 64 and the mean reported square is sigma^2 chi2(960)
    // / 960 (16 batches, 15 degrees of freedom per seed): their ratio's root lies in [0.62, 1.49]
    // but for 1e-4 of cases (Wilson-Hilferty quantiles at 3.9 standard deviations). Points of
    // sigma 0.05 are left out: their error is near float rounding.
    const ClosedForm& form = closedForms()[0];
    const CompileResult kernel = test::compileSourceOrFail(form.glsl, groundTruth());
    std::vector<std::vector<double>> means;
    std::vector<std::vector<double>> sigmas;
    const std::vector<float> inputs = inputsFor(1, &means, &sigmas);
    std::vector<double> actual(means.size());
    std::vector<double> reported(means.size());
    constexpr unsigned seeds = 64;
    for (unsigned seed = 1; seed <= seeds; ++seed) {
        const std::vector<float> values =
            test::evaluateOrFail(kernel, inputs, test::sampling(1600, seed));
        for (std::size_t i = 0; i < means.size(); ++i) {
            const double e = values[2 * i] - form.exact(means[i].data(), sigmas[i].data());
            actual[i] += e * e / seeds;
            reported[i] += values[2 * i + 1] * values[2 * i + 1] / seeds;
        }
    }
    for (std::size_t i = 0; i < means.size(); ++i) {
        if (sigmas[i][0] < 0.1) continue;
        const double ratio = std::sqrt(actual[i] / reported[i]);
        INFO("mean " << means[i][0] << ", sigma " << sigmas[i][0] << ": rms error "
                     << std::sqrt(actual[i]) << ", rms standard error " << std::sqrt(reported[i]));
        CHECK(ratio >= 0.62);
        CHECK(ratio <= 1.49);
    }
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
    const std::vector<float> otherInputs = {0.25F, 0.5F, -1.0F, 2.5F};
    auto run = [&](const std::vector<float>& points, unsigned samples, std::uint64_t seed) {
        EvalOptions options = test::sampling(samples, seed);
        options.cacheDir = dir.string();
        return test::lavapipe().evaluate(kernel, points, options, {});
    };
    const Evaluation computed = run(inputs, 64, 1);
    const Evaluation reread = run(inputs, 64, 1);
    CHECK_FALSE(computed.fromCache);
    CHECK(reread.fromCache);
    CHECK(reread.values == computed.values);
    // Any change of what decides the results is a different entry.
    CHECK_FALSE(run(inputs, 64, 2).fromCache);
    CHECK_FALSE(run(inputs, 65, 1).fromCache);
    CHECK_FALSE(run(otherInputs, 64, 1).fromCache);
    std::filesystem::remove_all(dir);
}

TEST_CASE("every sample counts, also beyond lavapipe's loop limit", "[lavapipe]") {
    // lavapipe stops a shader's loops after 65,535 iterations without a word; 100,000 samples of
    // x itself (x = m + s z) must still average every offset drawn: the mean of the 16 batches'
    // means of z, from the same offsets in double, within float rounding of the sums (1e-6 of
    // the sample spread). The supersampling kernel's plain mean likewise.
    constexpr unsigned kMany = 100000;
    const char* glsl = "float shade(float x) { return x; }";
    const std::vector<float> inputs = {0.25F, 1.0F};
    for (const bool batched : {true, false}) {
        CompileOptions options;
        options.kernel = batched ? Kernel::SampleMeanAndError : Kernel::SampleMean;
        const unsigned batches = batched ? 16 : 1;
        const std::vector<float> z = numeric::gaussianOffsets(kMany, 1, 3, batches);
        std::vector<double> sums(batches, 0.0);
        std::vector<double> counts(batches, 0.0);
        for (std::size_t i = 0; i < kMany; ++i) {
            sums[i * batches / kMany] += z[i];
            counts[i * batches / kMany] += 1.0;
        }
        double expected = 0.0;
        for (unsigned b = 0; b < batches; ++b) expected += sums[b] / counts[b] / batches;
        const std::vector<float> got = test::evaluateOrFail(
            test::compileSourceOrFail(glsl, options), inputs, test::sampling(kMany, 3));
        INFO((batched ? "ground truth" : "supersampling") << ": " << got[0] - 0.25 << " vs "
                                                           << expected);
        CHECK(std::abs((got[0] - 0.25) - expected) <= 1e-6);
    }
}
