// The band-limited variant on lavapipe: zero variance gives the original shader back; the exact
// rules agree with double-precision quadrature; approximate ones stay within their documented
// tolerance; extreme inputs give no NaN, no infinity and no negative variance.
#include "glslang_module.hpp"
#include "lavapipe.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <numbers>

namespace {

using namespace blc;

CompileOptions bandlimited() {
    CompileOptions options;
    options.kernel = Kernel::Bandlimited;
    return options;
}

// E[f(X)] and Var[f(X)] for X ~ N(m, s^2) by Simpson's rule over m +- 12 s (cut at `lowest`,
// the end of f's domain), split at the points where f jumps or kinks so that every piece is
// smooth.
std::pair<double, double> quadrature(
    const std::function<double(double)>& f, double m, double s,
    const std::function<std::vector<double>(double, double)>& breaks, double lowest = -INFINITY) {
    const double lo = std::max(m - 12.0 * s, lowest);
    const double hi = m + 12.0 * s;
    std::vector<double> edges = {lo};
    for (const double b : breaks(lo, hi))
        if (b > lo && b < hi) edges.push_back(b);
    edges.push_back(hi);
    double mean = 0.0;
    double second = 0.0;
    for (std::size_t piece = 0; piece + 1 < edges.size(); ++piece) {
        const double a = edges[piece];
        const double b = edges[piece + 1];
        // Enough steps for the Gaussian (s) and for oscillations of period ~1.
        const int n = 2 * static_cast<int>(std::max(64.0, 40.0 * (b - a) * (1.0 / s + 1.0)) / 2);
        const double h = (b - a) / n;
        for (int i = 0; i <= n; ++i) {
            // Ends one ulp inside the piece, so that f takes its value on this side of a jump.
            const double x = std::clamp(a + i * h, std::nextafter(a, b), std::nextafter(b, a));
            const double weight = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
            const double z = (x - m) / s;
            const double density = std::exp(-0.5 * z * z) / (s * std::sqrt(2.0 * std::numbers::pi));
            const double fx = f(x);
            mean += weight * h / 3.0 * fx * density;
            second += weight * h / 3.0 * fx * fx * density;
        }
    }
    return {mean, std::max(second - mean * mean, 0.0)};
}

std::vector<double> none(double, double) { return {}; }
std::vector<double> integers(double lo, double hi) {
    std::vector<double> points;
    for (double k = std::ceil(lo); k <= hi; k += 1.0) points.push_back(k);
    return points;
}
std::function<std::vector<double>(double, double)> at(std::vector<double> points) {
    return [points](double, double) { return points; };
}

struct RuleCase {
    const char* glsl;  // the body of float shade(float x)
    std::function<double(double)> f;
    std::function<std::vector<double>(double, double)> breaks;
    double maxVariance;  // beyond it the moments overflow float, or quadrature is out of reach
};

const std::vector<RuleCase>& exactCases() {
    static const std::vector<RuleCase> cases = {
        {"return sin(x);", [](double x) { return std::sin(x); }, none, 1e4},
        {"return cos(x);", [](double x) { return std::cos(x); }, none, 1e4},
        {"return exp(x);", [](double x) { return std::exp(x); }, none, 4.0},
        {"return abs(x);", [](double x) { return std::abs(x); }, at({0.0}), 1e4},
        {"return sign(x);", [](double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }, at({0.0}),
         1e4},
        {"return fract(x);", [](double x) { return x - std::floor(x); }, integers, 1e2},
        {"return floor(x);", [](double x) { return std::floor(x); }, integers, 1e2},
        {"return step(0.25, x);", [](double x) { return x < 0.25 ? 0.0 : 1.0; }, at({0.25}), 1e4},
        {"return x < 0.7 ? 2.0 : -1.0;", [](double x) { return x < 0.7 ? 2.0 : -1.0; }, at({0.7}),
         1e4},
        {"return clamp(x, -0.5, 1.5);", [](double x) { return std::clamp(x, -0.5, 1.5); },
         at({-0.5, 1.5}), 1e4},
        {"return smoothstep(-1.0, 2.0, x);",
         [](double x) {
             const double t = std::clamp((x + 1.0) / 3.0, 0.0, 1.0);
             return t * t * (3.0 - 2.0 * t);
         },
         at({-1.0, 2.0}), 1e4},
        {"return max(x, 0.3);", [](double x) { return std::max(x, 0.3); }, at({0.3}), 1e4},
        {"return min(x, 0.3);", [](double x) { return std::min(x, 0.3); }, at({0.3}), 1e4},
        {"return x * x;", [](double x) { return x * x; }, none, 1e4},
        {"return 3.0 * x - 1.0;", [](double x) { return 3.0 * x - 1.0; }, none, 1e4},
    };
    return cases;
}

const std::vector<double> kMeans = {-2.7, -0.5, 0.0, 0.3, 1.0, 3.7};
const std::vector<double> kVariances = {1e-12, 1e-6, 1e-2, 1.0, 1e2, 1e4};

}  // namespace

TEST_CASE("the exact rules agree with quadrature", "[lavapipe]") {
    for (const RuleCase& c : exactCases()) {
        INFO(c.glsl);
        const CompileResult kernel = test::compileSourceOrFail(
            std::string("float shade(float x) { ") + c.glsl + " }", bandlimited());
        std::vector<float> inputs;
        std::vector<std::pair<double, double>> points;
        for (const double m : kMeans)
            for (const double v : kVariances)
                if (v <= c.maxVariance) {
                    inputs.insert(inputs.end(), {static_cast<float>(m), static_cast<float>(v)});
                    points.emplace_back(static_cast<float>(m), static_cast<float>(v));
                }
        const std::vector<float> values = test::evaluateOrFail(kernel, inputs);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const auto [m, v] = points[i];
            const auto [mean, variance] = quadrature(c.f, m, std::sqrt(v), c.breaks);
            INFO("m = " << m << ", v = " << v << ": mean " << values[2 * i] << " vs " << mean
                        << ", variance " << values[2 * i + 1] << " vs " << variance);
            // Float rounding of the rule's terms (their size is that of the second moment), and
            // the erf approximation's 1.5e-7 for the probabilities.
            const double scale = 1.0 + std::sqrt(variance + mean * mean);
            CHECK(std::abs(values[2 * i] - mean) <= 2e-5 * scale);
            CHECK(std::abs(values[2 * i + 1] - variance) <= 4e-5 * scale * scale);
        }
    }
}

// With exact arithmetic on both sides: otherwise lavapipe fuses a multiply into an add only where
// the product has one use, and the variant's variance code uses the means a second time.
TEST_CASE("zero variance gives the original shader", "[lavapipe]") {
    for (const std::string& file : test::corpusFiles()) {
        INFO(file);
        CompileOptions exact;
        exact.exactArithmetic = true;
        CompileOptions exactVariant = bandlimited();
        exactVariant.exactArithmetic = true;
        const CompileResult original = test::compileOrFail(file, exact);
        const CompileResult variant = test::compileOrFail(file, exactVariant);
        std::vector<float> inputs;
        const unsigned n = original.entry.parameterComponents[0];
        for (unsigned i = 0; i < 256; ++i) {
            for (unsigned p = 0; p < original.entry.parameterComponents.size(); ++p)
                for (unsigned c = 0; c < original.entry.parameterComponents[p]; ++c)
                    inputs.push_back(static_cast<float>(
                        std::fmod((i + 0.5) * (0.6180339887 + 0.1 * (c + p)), 1.0) * 320.0));
            for (unsigned c = 0; c < n; ++c) inputs.push_back(0.0F);
        }
        const std::vector<float> a = test::evaluateOrFail(original, inputs);
        const std::vector<float> b = test::evaluateOrFail(variant, inputs);
        const unsigned m = original.entry.resultComponents;
        std::size_t differing = 0;
        for (std::size_t point = 0; point < 256; ++point)
            for (unsigned c = 0; c < m; ++c) {
                const float x = a[point * m + c];
                const float mean = b[point * 2 * m + c];
                const float var = b[point * 2 * m + m + c];
                const bool same = x == mean || (std::isnan(x) && std::isnan(mean));
                differing += same ? 0 : 1;
                CHECK(var == 0.0F);
            }
        CHECK(differing == 0);
    }
}

TEST_CASE("approximate rules stay within their documented tolerance", "[lavapipe]") {
    // The box kernel of x^q, log x (Yang & Barnes) and the independence of 1/b from a in a / b
    // are approximations: where the mean is at least 6 standard deviations from the pole at 0,
    // within 1% of the result's magnitude plus spread; the variance within 30% (a box has the
    // Gaussian's variance but not its tails). The reference integrates from 5.9 standard deviations
    // below the mean, short of the pole (a Gaussian through a pole has no moments; the mass cut is
    // 2e-9).
    struct Approximate {
        const char* glsl;
        std::function<double(double)> f;
    };
    const std::vector<Approximate> cases = {
        {"return sqrt(x);", [](double x) { return std::sqrt(x); }},
        {"return inversesqrt(x);", [](double x) { return 1.0 / std::sqrt(x); }},
        {"return log(x);", [](double x) { return std::log(x); }},
        {"return pow(x, 2.5);", [](double x) { return std::pow(x, 2.5); }},
        {"return 1.0 / x;", [](double x) { return 1.0 / x; }},
        {"return -2.0 / x;", [](double x) { return -2.0 / x; }},
    };
    for (const Approximate& c : cases) {
        INFO(c.glsl);
        const CompileResult kernel = test::compileSourceOrFail(
            std::string("float shade(float x) { ") + c.glsl + " }", bandlimited());
        std::vector<float> inputs;
        std::vector<std::pair<double, double>> points;
        for (const double m : {0.5, 1.0, 3.0, 20.0})
            for (const double relative : {1e-3, 0.05, 1.0 / 6.0}) {  // sigma / m
                const double v = (relative * m) * (relative * m);
                inputs.insert(inputs.end(), {static_cast<float>(m), static_cast<float>(v)});
                points.emplace_back(static_cast<float>(m), static_cast<float>(v));
            }
        const std::vector<float> values = test::evaluateOrFail(kernel, inputs);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const auto [m, v] = points[i];
            const auto [mean, variance] =
                quadrature(c.f, m, std::sqrt(v), none, m - 5.9 * std::sqrt(v));
            INFO("m = " << m << ", v = " << v << ": mean " << values[2 * i] << " vs " << mean
                        << ", variance " << values[2 * i + 1] << " vs " << variance);
            CHECK(std::abs(values[2 * i] - mean) <= 1e-2 * (std::abs(mean) + std::sqrt(variance)));
            CHECK(std::abs(values[2 * i + 1] - variance) <=
                  0.3 * variance + 1e-6 * (1.0 + mean * mean));
        }
    }
}

TEST_CASE("extreme inputs give no NaN, no infinity, no negative variance", "[lavapipe]") {
    // Each rule at means on and near its domain's boundaries and variances from 0 to 1e30,
    // where the original function and the true moments are finite.
    struct Sweep {
        const char* glsl;
        double lowest;       // the smallest mean inside the domain
        double maxVariance;  // where the true moments stay finite in float
        double highest = 1e30;
    };
    const std::vector<Sweep> sweeps = {
        {"return sin(x);", -1e30, 1e30},
        {"return cos(x);", -1e30, 1e30},
        {"return exp(x);", -1e30, 40.0, 40.0},
        {"return abs(x);", -1e30, 1e30},
        {"return sign(x);", -1e30, 1e30},
        {"return fract(x);", -1e30, 1e30},
        {"return floor(x);", -1e30, 1e30},
        {"return step(0.25, x);", -1e30, 1e30},
        {"return clamp(x, -1.0, 1.0);", -1e30, 1e30},
        {"return smoothstep(-1.0, 1.0, x);", -1e30, 1e30},
        {"return max(x, 0.0);", -1e30, 1e30},
        {"return x * x;", -1e30, 1e15},
        {"return x < 0.5 ? 1.0 : 0.0;", -1e30, 1e30},
        {"return sqrt(x);", 0.0, 1e30},
        {"return inversesqrt(x);", 1e-30, 1e30},
        {"return log(x);", 1e-30, 1e30},
        {"return pow(x, 3.0);", 0.0, 1e10},
        {"return 1.0 / x;", 1e-30, 1e30},
        {"return atan(x, 1.0);", -1e30, 1e30},
    };
    const std::vector<double> means = {-1e4, -1.0,       -1e-6, 0.0,        1e-30, 1e-6,
                                       0.5,  1.0 - 1e-6, 1.0,   1.0 + 1e-6, 1e4};
    const std::vector<double> variances = {0.0, 1e-30, 1e-12, 1.0, 1e4, 1e12, 1e30};
    for (const Sweep& sweep : sweeps) {
        INFO(sweep.glsl);
        const CompileResult kernel = test::compileSourceOrFail(
            std::string("float shade(float x) { ") + sweep.glsl + " }", bandlimited());
        std::vector<float> inputs;
        for (const double m : means)
            for (const double v : variances)
                if (m >= sweep.lowest && m <= sweep.highest && v <= sweep.maxVariance)
                    inputs.insert(inputs.end(), {static_cast<float>(m), static_cast<float>(v)});
        const std::vector<float> values = test::evaluateOrFail(kernel, inputs);
        for (std::size_t i = 0; i < inputs.size() / 2; ++i) {
            INFO("m = " << inputs[2 * i] << ", v = " << inputs[2 * i + 1] << ": " << values[2 * i]
                        << ", " << values[2 * i + 1]);
            CHECK(std::isfinite(values[2 * i]));
            CHECK(std::isfinite(values[2 * i + 1]));
            CHECK(values[2 * i + 1] >= 0.0F);
        }
    }
}
