// The clamped domain (rules.md §5): Li et al.'s renormalised box kernel on the range the range
// analysis gives, against Gaussian quadrature, on the worked example of rules.md and on the
// three functions of the paper's supplement, figure 1.
#include "lavapipe.hpp"
#include "quadrature.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

namespace {

using namespace blc;

// E[f(X)] for X ~ N(m, v).
double gaussianMean(const std::function<double(double)>& f, double m, double v) {
    return test::quadrature(f, m, std::sqrt(v), test::none).first;
}

// The band-limited means of `glsl` (the body of float shade(float x)) at means `ms`, variance v.
std::vector<float> means(const std::string& glsl, const char* rules, const std::vector<double>& ms,
                         double v) {
    std::vector<std::pair<double, double>> points;
    for (const double m : ms) points.emplace_back(m, v);
    std::vector<float> out;
    for (const auto& [mean, variance] : test::moments(glsl, rules, points)) out.push_back(mean);
    return out;
}

}  // namespace

TEST_CASE("the worked example: exp(-x^2) at m = 1, v = 1/4", "[lavapipe]") {
    // Exact (1 + 2v)^(-1/2) exp(-m^2 / (1 + 2v)) = 0.4192. x^2 has mean 1.25, variance 1.125 and
    // the range [0, inf): -x^2 lives on (-inf, 0], 1.25 from its bound, within sqrt(3 * 1.125).
    // The box is cut there, Y2 = 1.25, and widened below, Y1 = 3 * 1.125 / 1.25 = 2.7; its mean
    // of exp is 0.4215 (rules.md). The Gaussian on the whole line gives exp(-1.25 + 1.125 / 2).
    const double exact = std::exp(-1.0 / 1.5) / std::sqrt(1.5);
    CHECK(exact == Approx(gaussianMean([](double x) { return std::exp(-x * x); }, 1.0, 0.25)));
    const double y1 = 2.7;
    const double y2 = 1.25;
    const double m = -1.25;
    const double box = y2 / (y1 * (y1 + y2)) * (std::exp(m) - std::exp(m - y1)) +
                       y1 / (y2 * (y1 + y2)) * (std::exp(m + y2) - std::exp(m));
    CHECK(box == Approx(0.4215).margin(1e-4));
    for (const char* rules : {"blc", "li20"}) {
        INFO(rules);
        CHECK(means("return exp(-(x * x));", rules, {1.0}, 0.25)[0] == Approx(box).epsilon(1e-5));
    }
    CHECK(means("return exp(-(x * x));", "yb18", {1.0}, 0.25)[0] ==
          Approx(std::exp(-1.25 + 0.5625)).epsilon(1e-5));
}

TEST_CASE("the supplement's figure 1: exp(-x^2), exp(-2x^2), sin(x^2) at v = 1/4", "[lavapipe]") {
    // The largest error over m in [-3, 3] (steps of 1/4) of the renormalised box (li20) and of
    // the Gaussian on the whole line (yb18), against quadrature. Measured: exp(-x^2) 0.026
    // against 0.091, exp(-2 x^2) 0.032 against 0.78; on sin(x^2) the box is the worse, 0.26
    // against 0.16, which is why blc keeps sin's closed form. The bounds leave 20% above the
    // measurement.
    struct Curve {
        const char* glsl;
        std::function<double(double)> f;
        double boxBound;
        double gaussianAtLeast;
    };
    const std::vector<Curve> curves = {
        {"return exp(-(x * x));", [](double x) { return std::exp(-x * x); }, 0.032, 0.085},
        {"return exp(-2.0 * (x * x));", [](double x) { return std::exp(-2.0 * x * x); }, 0.039,
         0.7},
        {"return sin(x * x);", [](double x) { return std::sin(x * x); }, 0.32, 0.0},
    };
    std::vector<double> ms;
    for (int i = 0; i <= 24; ++i) ms.push_back(-3.0 + 0.25 * i);
    for (const Curve& c : curves) {
        INFO(c.glsl);
        const std::vector<float> box = means(c.glsl, "li20", ms, 0.25);
        const std::vector<float> gaussian = means(c.glsl, "yb18", ms, 0.25);
        double boxError = 0.0;
        double gaussianError = 0.0;
        for (std::size_t i = 0; i < ms.size(); ++i) {
            const double exact = gaussianMean(c.f, ms[i], 0.25);
            boxError = std::max(boxError, std::abs(box[i] - exact));
            gaussianError = std::max(gaussianError, std::abs(gaussian[i] - exact));
        }
        INFO("box " << boxError << ", Gaussian " << gaussianError);
        CHECK(boxError <= c.boxBound);
        CHECK(gaussianError >= c.gaussianAtLeast);
        if (c.gaussianAtLeast > 0.0)
            CHECK(boxError * 3.0 < gaussianError);
        else
            CHECK(gaussianError < boxError);
    }
}

TEST_CASE("mod of a sum of floors goes over the integers", "[lavapipe]") {
    // K = floor(x) + floor(y) only takes integer values. The exact E[mod(K, 2)] = P(K odd) comes
    // from the cells' normal masses; the rule takes K as a discretized normal of K's mean and
    // variance. Measured over 400 points in [-5, 5]^2: the mean error at most 0.07 and the
    // largest 0.134 (at the edges of cells, where K is the sum of two Bernoulli-like parts);
    // a Gaussian through mod's jumps (yb18) errs by 0.1 to 0.5 on average, up to 1.08.
    const std::string source = "float shade(vec2 p) { return mod(floor(p.x) + floor(p.y), 2.0); }";
    auto oddProbability = [](double mx, double my, double v) {
        auto cells = [v](double m) {  // P(floor X even), P(floor X odd)
            const double s = std::sqrt(v);
            double even = 0.0;
            double odd = 0.0;
            for (double k = std::floor(m - 10 * s); k <= m + 10 * s; ++k) {
                const double p = 0.5 * (std::erfc((k - m) / (s * std::sqrt(2.0))) -
                                        std::erfc((k + 1 - m) / (s * std::sqrt(2.0))));
                (std::fmod(std::abs(k), 2.0) == 0.0 ? even : odd) += p;
            }
            return std::pair{even, odd};
        };
        const auto [ex, ox] = cells(mx);
        const auto [ey, oy] = cells(my);
        return ex * oy + ox * ey;
    };
    const std::vector<double> variances = {0.0004, 0.0025, 0.01, 0.04, 0.1, 0.25, 1.0};
    for (const char* rules : {"blc", "yb18"}) {
        CompileOptions options = test::bandlimited(rules);
        const CompileResult kernel = test::compileSourceOrFail(source, options);
        for (const double v : variances) {
            INFO(rules << ", v = " << v);
            std::vector<float> inputs;
            std::vector<double> expected;
            for (int i = 0; i < 60; ++i) {
                const double x = -5.0 + 10.0 * std::fmod(i * 0.6180339887, 1.0);
                const double y = -5.0 + 10.0 * std::fmod(i * 0.7548776662 + 0.3, 1.0);
                inputs.insert(inputs.end(), {static_cast<float>(x), static_cast<float>(y),
                                             static_cast<float>(v), static_cast<float>(v)});
                expected.push_back(oddProbability(static_cast<float>(x), static_cast<float>(y),
                                                  static_cast<float>(v)));
            }
            const std::vector<float> values = test::evaluateOrFail(kernel, inputs);
            double sum = 0.0;
            double largest = 0.0;
            for (std::size_t i = 0; i < expected.size(); ++i) {
                const double error = std::abs(values[2 * i] - expected[i]);
                sum += error;
                largest = std::max(largest, error);
            }
            const double mean = sum / static_cast<double>(expected.size());
            INFO("mean error " << mean << ", largest " << largest);
            if (std::string(rules) == "blc") {
                CHECK(mean <= 0.08);
                CHECK(largest <= 0.16);
            } else if (v >= 0.0025) {
                CHECK(mean >= 0.09);  // what the integer rule is there to avoid
            }
        }
    }
}
