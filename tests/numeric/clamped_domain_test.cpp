// The clamped domain (docs/rules.md §5): Li et al.'s renormalised box kernel on the range the range
// analysis gives, against Gaussian quadrature, on the worked example of docs/rules.md §5 and on the
// three functions of the paper's supplement, figure 1.
#include "lavapipe.hpp"
#include "quadrature.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>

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

// E[g(X)] under the renormalised box of docs/rules.md §5 on [m - down, m + up]: uniform pieces
// on each side of m whose masses put the mean at m, `down` wherever the variance is v, found by
// bisection on the variance (each piece's average by box quadrature), but no further than `room`.
double renormalisedBox(const std::function<double(double)>& g, double m, double v, double up,
                       double room, const test::Breaks& breaks = test::none) {
    auto moment = [&](double down, const std::function<double(double)>& h) {
        const double left = up / (down + up);  // the mass left of m; the mean is then m
        // A piece [c - w, c + w] is the box of variance w^2 / 3 about c.
        auto average = [&](double a, double b) {
            return test::boxQuadrature(h, 0.5 * (a + b), (b - a) * (b - a) / 12.0, breaks).first;
        };
        return left * average(m - down, m) + (1.0 - left) * average(m, m + up);
    };
    auto square = [&](double x) { return (x - m) * (x - m); };
    double lo = 0.0;
    double hi = room;
    while (hi - lo > 1e-12 * room)
        (moment(0.5 * (lo + hi), square) < v ? lo : hi) = 0.5 * (lo + hi);
    return moment(hi, g);
}

// N(mu, s^2) truncated to [a, b], its expectations by the midpoint rule on 20000 points.
struct TruncatedGaussian {
    double a, b, mu, s;
    double expect(const std::function<double(double)>& f) const {
        double mass = 0.0;
        double sum = 0.0;
        for (int k = 0; k < 20000; ++k) {
            const double t = a + (b - a) * (k + 0.5) / 20000.0;
            const double w = std::exp(-0.5 * (t - mu) * (t - mu) / (s * s));
            mass += w;
            sum += w * f(t);
        }
        return sum / mass;
    }
};

// The truncation to [a, b] of mean m and variance v, by 2000 steps of moment matching in double
// (mu moved by the mean's miss, s^2 scaled by the variance's ratio).
TruncatedGaussian truncatedFit(double m, double v, double a, double b) {
    TruncatedGaussian g{a, b, m, std::sqrt(v)};
    for (int step = 0; step < 2000; ++step) {
        const double mean = g.expect([](double t) { return t; });
        const double var = g.expect([mean](double t) { return (t - mean) * (t - mean); });
        g.mu += m - mean;
        g.s *= std::sqrt(v / var);
    }
    return g;
}

// The moments of 0.5 + 0.5 sin(X) for X ~ N(m, v), from sin's closed forms E sin X = sin(m)
// e^(-v/2), E sin^2 X = (1 - cos(2m) e^(-2v)) / 2.
std::pair<double, double> halfSineMoments(double m, double v) {
    const double mean = std::sin(m) * std::exp(-0.5 * v);
    const double second = 0.5 * (1.0 - std::cos(2.0 * m) * std::exp(-2.0 * v));
    return {0.5 + 0.5 * mean, 0.25 * (second - mean * mean)};
}

}  // namespace

TEST_CASE("the worked example: exp(-x^2) at m = 1, v = 1/4", "[lavapipe]") {
    // Exact (1 + 2v)^(-1/2) exp(-m^2 / (1 + 2v)) = 0.4192. x^2 has mean 1.25, variance 1.125 and
    // the range [0, inf), so -x^2 has mean -1.25 and variance 1.125 on (-inf, 0]. yb18 takes the
    // Gaussian on the whole line, exp(-1.25 + 1.125 / 2); Rule #3 the second-order expansion
    // e^-1 (1 + (2 m^2 - 1) v) = 1.25 / e.
    const double exact = std::exp(-1.0 / 1.5) / std::sqrt(1.5);
    CHECK(exact == Approx(gaussianMean([](double x) { return std::exp(-x * x); }, 1.0, 0.25)));
    const double m = -1.25;
    const double v = 1.125;
    const std::string glsl = "return exp(-(x * x));";
    CHECK(means(glsl, "yb18", {1.0}, 0.25)[0] == Approx(std::exp(m + 0.5 * v)).epsilon(1e-5));
    CHECK(means(glsl, "li20:taylor", {1.0}, 0.25)[0] == Approx(1.25 / std::exp(1.0)).epsilon(1e-5));

    // The renormalised box (docs/rules.md §5), its upper piece reaching the bound at 0.
    const double box = renormalisedBox([](double x) { return std::exp(x); }, m, v, -m, 100.0);
    CHECK(box == Approx(0.4215).margin(1e-4));  // docs/rules.md's figure
    // The rule evaluates closed forms in float: a few ulp of e^m and e^(m + y2) over y1 + y2.
    CHECK(means(glsl, "li20:box", {1.0}, 0.25)[0] == Approx(box).epsilon(1e-5));

    // blc integrates exp(-x^2) against x's Gaussian itself: the exact value.
    CHECK(means(glsl, "blc", {1.0}, 0.25)[0] == Approx(exact).epsilon(1e-5));

    // Rule #1 (li20): the N(mu, s^2) whose truncation to (-inf, 0] has mean m and variance v.
    // With b = -mu / s and L = phi(b) / Phi(b), that truncation has mean mu - s L and variance
    // s^2 (1 - b L - L^2): b solves (L + b) / sqrt(1 - b L - L^2) = -m / sqrt(v), by bisection
    // in double, and E e^X = e^(mu + s^2 / 2) Phi(b - s) / Phi(b).
    auto ratio = [](double b) {
        const double l = test::normalPdf(b) / test::normalCdf(b);
        return (l + b) / std::sqrt(1.0 - b * l - l * l);
    };
    double lo = -8.0;
    double hi = 12.0;
    while (hi - lo > 1e-12)
        (ratio(0.5 * (lo + hi)) < -m / std::sqrt(v) ? lo : hi) = 0.5 * (lo + hi);
    const double l = test::normalPdf(lo) / test::normalCdf(lo);
    const double s = std::sqrt(v / (1.0 - lo * l - l * l));
    const double truncated =
        std::exp(-lo * s + 0.5 * s * s) * test::normalCdf(lo - s) / test::normalCdf(lo);
    // The rule's normal masses carry the erf approximation's absolute 1.5e-7 (docs/rules.md),
    // relative 1.5e-7 / Phi(b - s) = 3.7e-4 on the tail mass Phi(b - s) = 4e-4 that E is
    // proportional to; its float bisection adds about 1e-5.
    const double tolerance = 1.5e-7 / test::normalCdf(lo - s) + 1e-5;
    CHECK(means(glsl, "li20", {1.0}, 0.25)[0] == Approx(truncated).epsilon(tolerance));
    CHECK(std::abs(truncated - exact) < 0.001);  // the truncated Gaussian is close to the truth
}

TEST_CASE("the supplement's figure 1: exp(-x^2), exp(-2x^2), sin(x^2) at v = 1/4", "[lavapipe]") {
    // The largest error over m in [-3, 3] (steps of 1/4), against quadrature, of Rule #1 with
    // the truncated Gaussian (li20), the renormalised box and tent, and of the Gaussian on the
    // whole line (yb18). The figures themselves are a benchmark (`blc bench --kernels`,
    // bench/kernels/kernels.md); asserted here is the paper's claim: knowing that x^2 >= 0, the
    // truncated Gaussian beats the whole line on all three, and for exp, whose argument is <= 0,
    // so do the box and the tent.
    struct Curve {
        const char* glsl;
        std::function<double(double)> f;
        bool boundedExp;
    };
    const std::vector<Curve> curves = {
        {"return exp(-(x * x));", [](double x) { return std::exp(-x * x); }, true},
        {"return exp(-2.0 * (x * x));", [](double x) { return std::exp(-2.0 * x * x); }, true},
        {"return sin(x * x);", [](double x) { return std::sin(x * x); }, false},
    };
    const std::array<const char*, 4> sets = {"li20", "li20:box", "li20:tent", "yb18"};
    std::vector<double> ms;
    for (int i = 0; i <= 24; ++i) ms.push_back(-3.0 + 0.25 * i);
    for (const Curve& c : curves) {
        std::vector<double> exact;
        for (const double m : ms) exact.push_back(gaussianMean(c.f, m, 0.25));
        std::array<double, 4> largest{};
        for (std::size_t k = 0; k < sets.size(); ++k) {
            const std::vector<float> values = means(c.glsl, sets[k], ms, 0.25);
            for (std::size_t i = 0; i < ms.size(); ++i)
                largest[k] = std::max(largest[k], std::abs(values[i] - exact[i]));
        }
        INFO(c.glsl << ": Gaussian " << largest[0] << ", box " << largest[1] << ", tent "
                    << largest[2] << ", whole line " << largest[3]);
        CHECK(largest[0] < largest[3]);
        if (c.boundedExp) {
            CHECK(largest[1] < largest[3]);
            CHECK(largest[2] < largest[3]);
        }
    }
}

TEST_CASE("Rule #2 matches the mode and the peak", "[lavapipe]") {
    // exp X has the log-normal density, whose mode is e^(m - v) and whose peak height p gives
    // 1 / (2 pi p^2) = v e^(2m - v). For X^2 the peak away from 0 lies at r^2 with r the larger
    // root of r^2 - |m| r + v; found here by a fine search of the density itself, down from
    // y = 4 m^2 to its first local maximum.
    const std::vector<std::pair<double, double>> points = {{1.0, 0.1}, {2.0, 0.25}, {-1.0, 0.04}};
    const std::vector<std::pair<float, float>> exp =
        test::moments("return exp(x);", "li20:mode", points);
    const std::vector<std::pair<float, float>> square =
        test::moments("return x * x;", "li20:mode", points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto [m, v] = points[i];
        INFO("m = " << m << ", v = " << v);
        CHECK(exp[i].first == Approx(std::exp(m - v)).epsilon(1e-5));
        CHECK(exp[i].second == Approx(v * std::exp(2 * m - v)).epsilon(1e-4));
        auto density = [m, v](double y) {  // of X^2 at y > 0
            const double r = std::sqrt(y);
            const double g = 1.0 / std::sqrt(2.0 * M_PI * v);
            return g *
                   (std::exp(-(r - m) * (r - m) / (2 * v)) +
                    std::exp(-(r + m) * (r + m) / (2 * v))) /
                   (2 * r);
        };
        double mode = 4 * m * m;
        double peak = density(mode);
        for (double y = mode; y > 0.0 && density(y) >= peak; y -= m * m * 1e-6) {
            peak = density(y);
            mode = y;
        }
        CHECK(square[i].first == Approx(mode).epsilon(1e-3));
        CHECK(square[i].second == Approx(1.0 / (2 * M_PI * peak * peak)).epsilon(2e-3));
    }
    // Where m^2 < 4v the density has no peak besides its pole at 0: the exact moments.
    const auto flat = test::moments("return x * x;", "li20:mode", {{0.5, 0.1}});
    CHECK(flat[0].first == Approx(0.35).epsilon(1e-6));
    CHECK(flat[0].second == Approx(4 * 0.25 * 0.1 + 2 * 0.01).epsilon(1e-5));
}

TEST_CASE("Rule #3 is the second-order expansion in the clamped domain", "[lavapipe]") {
    // exp(-x^2) on the whole line: e^(-m^2) (1 + (2 m^2 - 1) v).
    const std::vector<std::pair<double, double>> points = {{0.0, 0.01}, {1.5, 0.25}, {-2.0, 0.04}};
    const auto values = test::moments("return exp(-(x * x));", "li20:taylor", points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto [m, v] = points[i];
        INFO("m = " << m << ", v = " << v);
        CHECK(values[i].first ==
              Approx(std::exp(-m * m) * (1 + (2 * m * m - 1) * v)).epsilon(1e-4).margin(1e-6));
    }
    // On a bounded argument: u = fract(x) lives on [0, 1], and u * (1 - u) is a quadratic of it,
    // so Rule #3 gives its exact moments under the Gaussian of u's moments (from fract's rule)
    // confined to [0, 1]; here against quadrature of that truncated Gaussian, u's moments by
    // quadrature of fract (fract's rule is exact to 1e-6).
    const std::vector<std::pair<double, double>> bounded = {{0.3, 0.01}, {0.05, 0.01}, {2.9, 0.04}};
    const auto g =
        test::moments("float u = fract(x); return u * (1.0 - u);", "li20:taylor", bounded);
    for (std::size_t i = 0; i < bounded.size(); ++i) {
        const auto [m, variance] =
            test::quadrature([](double x) { return x - std::floor(x); }, bounded[i].first,
                             std::sqrt(bounded[i].second), test::integers);
        const double s = std::sqrt(variance);
        double mass = 0.0;
        double first = 0.0;
        double second = 0.0;
        for (int k = 0; k < 100000; ++k) {  // midpoints of [0, 1]
            const double t = (k + 0.5) / 100000.0;
            const double w = std::exp(-0.5 * (t - m) * (t - m) / (s * s));
            const double y = t * (1.0 - t);
            mass += w;
            first += w * y;
            second += w * y * y;
        }
        const double mean = first / mass;
        INFO("fract's moments " << m << ", " << s * s);
        CHECK(g[i].first == Approx(mean).epsilon(1e-4));
        CHECK(g[i].second == Approx(second / mass - mean * mean).epsilon(2e-3));
    }
    // x (1 - x) on x in (-inf, inf) is a quadratic: mean m (1 - m) - v, variance
    // (1 - 2m)^2 v + 2 v^2, exactly (the t^4 term of the square included).
    const auto quadratic = test::moments("return x * (1.0 - x);", "li20:taylor", points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto [m, v] = points[i];
        CHECK(quadratic[i].first == Approx(m * (1 - m) - v).epsilon(1e-5).margin(1e-6));
        CHECK(quadratic[i].second ==
              Approx((1 - 2 * m) * (1 - 2 * m) * v + 2 * v * v).epsilon(1e-4).margin(1e-7));
    }
}

TEST_CASE("Rule #3 through each smooth function uses its record's derivatives", "[lavapipe]") {
    // f(X) on the whole line (or far inside its domain) to second order: the mean
    // f(m) + f''(m) v / 2 and the variance f'(m)^2 v + f''(m)^2 v^2 / 2 (t^3 and t^4 of a
    // Gaussian), with f' and f'' written out here by hand.
    struct Case {
        const char* body;
        double m;
        std::function<double(double)> f, f1, f2;
    };
    const double ln2 = std::numbers::ln2;
    const std::vector<Case> cases = {
        {"return sin(x);", 0.7, [](double x) { return std::sin(x); },
         [](double x) { return std::cos(x); }, [](double x) { return -std::sin(x); }},
        {"return cos(x);", 0.7, [](double x) { return std::cos(x); },
         [](double x) { return -std::sin(x); }, [](double x) { return -std::cos(x); }},
        {"return exp(x);", 0.3, [](double x) { return std::exp(x); },
         [](double x) { return std::exp(x); }, [](double x) { return std::exp(x); }},
        {"return exp2(x);", 0.3, [](double x) { return std::exp2(x); },
         [&](double x) { return ln2 * std::exp2(x); },
         [&](double x) { return ln2 * ln2 * std::exp2(x); }},
        {"return log(x);", 2.0, [](double x) { return std::log(x); },
         [](double x) { return 1 / x; }, [](double x) { return -1 / (x * x); }},
        {"return log2(x);", 2.0, [](double x) { return std::log2(x); },
         [&](double x) { return 1 / (x * ln2); }, [&](double x) { return -1 / (x * x * ln2); }},
        {"return sqrt(x);", 2.0, [](double x) { return std::sqrt(x); },
         [](double x) { return 0.5 / std::sqrt(x); },
         [](double x) { return -0.25 / (x * std::sqrt(x)); }},
        {"return inversesqrt(x);", 2.0, [](double x) { return 1 / std::sqrt(x); },
         [](double x) { return -0.5 / (x * std::sqrt(x)); },
         [](double x) { return 0.75 / (x * x * std::sqrt(x)); }},
        {"return atan(x);", 0.6, [](double x) { return std::atan(x); },
         [](double x) { return 1 / (1 + x * x); },
         [](double x) { return -2 * x / ((1 + x * x) * (1 + x * x)); }},
        {"return pow(x, 3.5);", 2.0, [](double x) { return std::pow(x, 3.5); },
         [](double x) { return 3.5 * std::pow(x, 2.5); },
         [](double x) { return 3.5 * 2.5 * std::pow(x, 1.5); }},
    };
    const double v = 0.01;  // 20 standard deviations from log's and sqrt's domain end at m = 2
    for (const Case& c : cases) {
        INFO(c.body);
        const auto r = test::moments(c.body, "li20:taylor", {{c.m, v}});
        const double d1 = c.f1(c.m);
        const double d2 = c.f2(c.m);
        CHECK(r[0].first == Approx(c.f(c.m) + 0.5 * d2 * v).epsilon(1e-5));
        CHECK(r[0].second == Approx(d1 * d1 * v + 0.5 * d2 * d2 * v * v).epsilon(1e-4));
    }
}

TEST_CASE("mod of a sum of floors goes over the integers", "[lavapipe]") {
    // K = floor(x) + floor(y) only takes integer values. The rule takes K as the normal of K's
    // mean and variance discretized (P(K = k) its mass within 1/2 of k), so the reference builds
    // that from K's exact moments (the cells' normal masses) in double. The bound: the erf
    // approximation's 1.5e-7 on each of at most 33 masses (5e-6 on P), and K's float moments,
    // within 1e-6 of their size (< 10 here), moving P by at most its slope, the density at the
    // half-integers: 1 / (s sqrt(2 pi)) <= 14 per unit for s >= 0.028, and for a narrower K, whose
    // mean then lies within s^2 of an integer, far less: 2e-4 in all. The exact P(K odd) is printed
    // beside; a Gaussian through mod's jumps (yb18) errs more than this rule on average wherever v
    // >= 0.0025.
    const std::string source = "float shade(vec2 p) { return mod(floor(p.x) + floor(p.y), 2.0); }";
    auto normalMass = [](double lo, double hi, double m, double s) {
        return 0.5 * (std::erfc((lo - m) / (s * std::numbers::sqrt2)) -
                      std::erfc((hi - m) / (s * std::numbers::sqrt2)));
    };
    // P(K odd) from the cells' masses, and the discretized normal of K's moments.
    auto oddProbability = [&](double mx, double my, double v) {
        const double s = std::sqrt(v);
        auto cells = [&](double m) {  // P(floor X odd), E floor X, E (floor X)^2
            std::array<double, 3> out{};
            for (double k = std::floor(m - 10 * s); k <= m + 10 * s; ++k) {
                const double p = normalMass(k, k + 1, m, s);
                out[0] += std::fmod(std::abs(k), 2.0) == 1.0 ? p : 0.0;
                out[1] += p * k;
                out[2] += p * k * k;
            }
            return out;
        };
        const std::array<double, 3> x = cells(mx);
        const std::array<double, 3> y = cells(my);
        const double exact = x[0] * (1.0 - y[0]) + (1.0 - x[0]) * y[0];
        const double mean = x[1] + y[1];
        const double sk = std::sqrt(std::max(x[2] - x[1] * x[1] + y[2] - y[1] * y[1], 0.0));
        if (sk < 1e-6) return std::pair{exact, std::fmod(std::abs(std::round(mean)), 2.0)};
        double mass = 0.0;
        double odd = 0.0;
        for (double k = std::floor(mean - 9 * sk); k <= mean + 9 * sk; ++k) {
            const double p = normalMass(k - 0.5, k + 0.5, mean, sk);
            mass += p;
            odd += std::fmod(std::abs(k), 2.0) == 1.0 ? p : 0.0;
        }
        return std::pair{exact, odd / mass};
    };
    const std::vector<double> variances = {0.0004, 0.0025, 0.01, 0.04, 0.1, 0.25, 1.0};
    const CompileResult blc = test::compileSourceOrFail(source, test::bandlimited("blc"));
    const CompileResult yb18 = test::compileSourceOrFail(source, test::bandlimited("yb18"));
    for (const double v : variances) {
        INFO("v = " << v);
        std::vector<float> inputs;
        std::vector<std::pair<double, double>> expected;
        for (int i = 0; i < 60; ++i) {
            const double x = -5.0 + 10.0 * std::fmod(i * 0.6180339887, 1.0);
            const double y = -5.0 + 10.0 * std::fmod(i * 0.7548776662 + 0.3, 1.0);
            inputs.insert(inputs.end(), {static_cast<float>(x), static_cast<float>(y),
                                         static_cast<float>(v), static_cast<float>(v)});
            expected.push_back(oddProbability(static_cast<float>(x), static_cast<float>(y),
                                              static_cast<float>(v)));
        }
        const std::vector<float> values = test::evaluateOrFail(blc, inputs);
        const std::vector<float> whole = test::evaluateOrFail(yb18, inputs);
        double error = 0.0;
        double wholeError = 0.0;
        for (std::size_t i = 0; i < expected.size(); ++i) {
            const auto [exact, discretized] = expected[i];
            INFO("point " << i << ": " << values[2 * i] << " vs " << discretized << ", exact "
                          << exact);
            CHECK(std::abs(values[2 * i] - discretized) <= 2e-4);
            error += std::abs(values[2 * i] - exact) / static_cast<double>(expected.size());
            wholeError += std::abs(whole[2 * i] - exact) / static_cast<double>(expected.size());
        }
        INFO("mean error " << error << ", yb18's " << wholeError);
        if (v >= 0.0025) CHECK(error < wholeError);
    }
}

TEST_CASE("mod of a widely spread integer goes over its residues", "[lavapipe]") {
    // K = floor(x) + floor(y) spread over more than 2 integers (s > 2): mod(K, c) for a whole c
    // is c fract(X / c) - fract(X) with X = K + 1/2 + U (docs/rules.md §6), where X is taken as
    // Gaussian. The reference is K's exact law, the convolution of the cells' normal masses, in
    // double. The residues' law is uniform but for e^(-2 pi^2 s^2 / c^2) at these spreads, under
    // 1e-6 for c = 2 and 3 (1e-4: float rounding); for c = 10 it is not (up to 0.2), and the
    // Gaussian X carries its shape to within 1e-3 of the mean and 5e-3 of the variance. Before,
    // K was taken as continuous: the parity's mean was 1, not 1/2.
    auto normalMass = [](double lo, double hi, double m, double s) {
        return 0.5 * (std::erfc((lo - m) / (s * std::numbers::sqrt2)) -
                      std::erfc((hi - m) / (s * std::numbers::sqrt2)));
    };
    for (const double c : {2.0, 3.0, 10.0}) {
        const std::string source = "float shade(vec2 p) { return mod(floor(p.x) + floor(p.y), " +
                                   std::to_string(c) + "); }";
        const CompileResult blc = test::compileSourceOrFail(source, test::bandlimited("blc"));
        const std::vector<std::array<double, 3>> points = {
            {100.3, 50.2, 4.0}, {-7.7, 3.1, 9.0}, {0.4, 0.45, 25.0}};
        std::vector<float> inputs;
        for (const auto& [x, y, v] : points)
            inputs.insert(inputs.end(), {static_cast<float>(x), static_cast<float>(y),
                                         static_cast<float>(v), static_cast<float>(v)});
        const std::vector<float> values = test::evaluateOrFail(blc, inputs);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const auto [x, y, v] = points[i];
            const double s = std::sqrt(v);
            double mean = 0.0;
            double second = 0.0;
            for (double j = std::floor(x - 10 * s); j <= x + 10 * s; ++j)
                for (double k = std::floor(y - 10 * s); k <= y + 10 * s; ++k) {
                    const double p = normalMass(j, j + 1, x, s) * normalMass(k, k + 1, y, s);
                    const double r = (j + k) - c * std::floor((j + k) / c);
                    mean += p * r;
                    second += p * r * r;
                }
            const double variance = second - mean * mean;
            INFO("c = " << c << ", point " << i << ": " << values[2 * i] << ", "
                        << values[2 * i + 1] << " vs " << mean << ", " << variance);
            CHECK(std::abs(values[2 * i] - mean) <= (c < 10.0 ? 1e-4 : 1e-3));
            CHECK(std::abs(values[2 * i + 1] - variance) <= (c < 10.0 ? 1e-4 : 5e-3));
        }
    }
}

TEST_CASE("pow of a base bounded above takes the truncated Gaussian on its range", "[lavapipe]") {
    // b = 0.5 + 0.5 sin(x) lives on [0, 1]; b^20 is then E[B^20] for B the Gaussian of b's
    // moments (from sin's rule) truncated to [0, 1]. The reference fits that truncated Gaussian
    // in double by 2000 steps of moment matching and integrates by the midpoint rule (yb18's box
    // on the whole line, printed beside, integrates x^20 past 1). The points are where a truncated
    // Gaussian has b's moments ((1 - m)^2 > v near the upper bound).
    const std::vector<std::pair<double, double>> points = {{0.8, 0.05}, {1.0, 0.02}, {0.3, 0.1}};
    std::vector<std::pair<double, double>> base;
    for (const auto& [m, v] : points) base.push_back(halfSineMoments(m, v));
    const std::string glsl = "return pow(0.5 + 0.5 * sin(x), 20.0);";
    const auto bounded = test::moments(glsl, "blc", points);
    const auto whole = test::moments(glsl, "yb18", points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double m = base[i].first;
        const double v = base[i].second;
        const double expected =
            truncatedFit(m, v, 0.0, 1.0).expect([](double t) { return std::pow(t, 20.0); });
        INFO("b's moments " << m << ", " << v << ": expected " << expected << ", whole line "
                            << whole[i].first);
        CHECK(bounded[i].first == Approx(expected).epsilon(2e-3).margin(1e-5));
        CHECK(bounded[i].first <= 1.0F);
    }
    // li20:box: the renormalised box of docs/rules.md §5 on [0, 1] (its upper side cut at 1 - m
    // where that is nearer than sqrt(3 v), its lower side at 0). At x = 1.5, v = 0.2, b
    // has v > (1 - m)^2, where no truncated Gaussian matches: blc takes the same box there.
    std::vector<std::pair<double, double>> boxPoints = points;
    boxPoints.emplace_back(1.5, 0.2);
    std::vector<std::pair<double, double>> boxBase = base;
    boxBase.push_back(halfSineMoments(1.5, 0.2));
    const auto boxed = test::moments(glsl, "li20:box", boxPoints);
    const auto fallback = test::moments(glsl, "blc", {boxPoints.back()});
    for (std::size_t i = 0; i < boxPoints.size(); ++i) {
        const double m = boxBase[i].first;
        const double v = boxBase[i].second;
        const double up =
            std::min(1.0 + 1e-6 - m, std::sqrt(3.0 * v));  // b's range ends at 1 + 1e-6
        const double box = renormalisedBox([](double x) { return std::pow(x, 20.0); }, m, v, up, m);
        INFO("b's moments " << m << ", " << v);
        CHECK(boxed[i].first == Approx(box).epsilon(2e-3));
        if (i + 1 == boxPoints.size()) CHECK(fallback[0].first == Approx(box).epsilon(2e-3));
    }
}

TEST_CASE("exp of a value bounded above with a wide spread sees its bound", "[lavapipe]") {
    // exp(-40 (|x| - 0.12)) has its argument X below 4.8, 10 standard deviations above X's mean
    // at x = 5, v = 0.25 (X about -195, Var X = 400). The whole line's log-normal e^(m + v / 2)
    // = e^5 comes from the tail near m + v = 200, past the bound (at x = 3 it saturates at the
    // largest float). Rule #1's truncated Gaussian stands in for the law of a folded argument,
    // so it is not exact: the check is that the bound is seen, the mean within 1e-3 of
    // quadrature's (which is below 1e-3 at these points) and the variance below 0.1 (twice the
    // largest true one here), where the whole line misses by e^5 and more.
    const std::vector<std::pair<double, double>> points = {{5.0, 0.25}, {3.0, 0.25}, {-4.0, 1.0}};
    for (const char* rules : {"blc", "li20"}) {
        INFO(rules);
        const auto got = blc::test::moments("return exp(-40.0 * (abs(x) - 0.12));", rules, points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const auto [m, v] = points[i];
            const auto [mean, variance] = blc::test::quadrature(
                [](double x) { return std::exp(-40.0 * (std::abs(x) - 0.12)); }, m, std::sqrt(v),
                blc::test::at({0.0}));
            INFO("m = " << m << ", v = " << v << ": " << got[i].first << ", " << got[i].second
                        << " vs " << mean << ", " << variance);
            CHECK(std::abs(got[i].first - mean) <= 1e-3);
            CHECK(got[i].second <= 0.1);
        }
    }
}

TEST_CASE("fract of a bounded value takes the renormalised box on its range", "[lavapipe]") {
    // y = 1.5 (0.5 + 0.5 sin x) + 0.9 lives on [0.9, 2.4]: fract(y) is integrated against the
    // renormalised box of docs/rules.md §5 of y's moments (sin's closed forms) on that range, at
    // points where y's spread crosses 1 or 2, one where the box is cut at the upper bound
    // (x at 0.8) and one at the lower (x at -1.5). The slope goes through x * fract(y):
    // Cov(x, fract y) = beta Cov(x, y), with Cov(x, y) = 0.75 E[cos X] v (Stein) and
    // beta = Cov(fract Y, Y) / Var Y under the same box. The reference finds the box's lower
    // side by bisection on its variance and averages by quadrature in double; the rule uses
    // closed forms in float on a range the analysis widens by a few ulp: 2e-5 of each.
    const std::vector<std::pair<double, double>> points = {
        {0.8, 0.05}, {0.3, 0.1}, {-0.4, 0.3}, {-1.5, 0.2}};
    const std::string y = "float y = 1.5 * (0.5 + 0.5 * sin(x)) + 0.9; ";
    const auto got = test::moments(y + "return fract(y);", "blc", points);
    const auto product = test::moments(y + "return x * fract(y);", "blc", points);
    auto fract = [](double t) { return t - std::floor(t); };
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto [x, vx] = points[i];
        const auto [half, halfVariance] = halfSineMoments(x, vx);
        const double m = 1.5 * half + 0.9;
        const double v = 2.25 * halfVariance;
        // The box of half-width sqrt(3 v), or cut at a nearer bound and widened on the far side.
        const double width = std::sqrt(3.0 * v);
        const double up = 2.4 - m < width ? 2.4 - m : m - 0.9 < width ? 3.0 * v / (m - 0.9) : width;
        auto expect = [&](const std::function<double(double)>& f) {
            return renormalisedBox(f, m, v, up, m - 0.9, test::integers);
        };
        const double mean = expect(fract);
        const double variance = expect([&](double t) { return fract(t) * fract(t); }) - mean * mean;
        const double beta = expect([&](double t) { return (t - m) * fract(t); }) / v;
        const double crossCovariance = beta * 0.75 * std::cos(x) * std::exp(-0.5 * vx) * vx;
        INFO("x at " << x << ", v = " << vx << " (y: " << m << ", " << v << "): fract "
                     << got[i].first << ", " << got[i].second << " vs " << mean << ", " << variance
                     << "; Cov(x, fract y) " << product[i].first - x * got[i].first << " vs "
                     << crossCovariance);
        CHECK(std::abs(got[i].first - mean) <= 2e-5);
        CHECK(std::abs(got[i].second - variance) <= 2e-5);
        CHECK(std::abs(product[i].first - x * got[i].first - crossCovariance) <= 2e-5);
    }
}

TEST_CASE("an iterated fract keeps the range of its previous step", "[lavapipe]") {
    // fract(1.7 fract(x) + 0.13) at a spread of many periods of x: fract(x) is uniform on [0, 1),
    // and the result is twice as dense on [0.13, 0.83) as elsewhere: mean 0.4918 and variance
    // 0.0659, where the whole line's Gaussian of 1.7 fract(x) + 0.13's moments gives a uniform
    // fract, variance 1/12 (li20's rule). On [0.13, 1.83] the box of those moments is the
    // uniform law but for fract(x)'s departure from it (e^(-2 pi^2 v), 0.7% at v = 1/4): within
    // 1% of the standard deviation and 3% of the variance of quadrature of the composite.
    const std::vector<std::pair<double, double>> points = {{100.3, 0.25}, {-7.6, 1.0}};
    const std::string glsl = "return fract(1.7 * fract(x) + 0.13);";
    const auto bounded = test::moments(glsl, "blc", points);
    const auto whole = test::moments(glsl, "li20", points);
    const double jump = 0.87 / 1.7;  // where 1.7 fract(x) + 0.13 reaches 1
    auto breaks = [jump](double lo, double hi) {
        std::vector<double> at = test::integers(lo, hi);
        for (double k = std::floor(lo); k <= hi; k += 1.0) at.push_back(k + jump);
        std::sort(at.begin(), at.end());
        return at;
    };
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto [m, v] = points[i];
        const auto [mean, variance] = test::quadrature(
            [](double x) {
                const double f = 1.7 * (x - std::floor(x)) + 0.13;
                return f - std::floor(f);
            },
            m, std::sqrt(v), breaks);
        INFO("m = " << m << ", v = " << v << ": " << bounded[i].first << ", " << bounded[i].second
                    << " vs " << mean << ", " << variance << " (the whole line: " << whole[i].first
                    << ", " << whole[i].second << ")");
        CHECK(std::abs(bounded[i].first - mean) <= 0.01 * std::sqrt(variance));
        CHECK(std::abs(bounded[i].second - variance) <= 0.03 * variance);
        CHECK(std::abs(whole[i].second - variance) > 0.2 * variance);
    }
}

TEST_CASE("a value held at its bound by min or clamp: the box keeps a short side exact",
          "[lavapipe]") {
    // min(x, 0) of x ~ N(m, v) with m several standard deviations above 0 is 0 but for a tail:
    // mean -3e-16 and variance 9e-16 at m = 2.4, v = 0.1. The box of those moments on the
    // range (-inf, 0] has a side of 5e-14 against one of 0.05, and the short side's average,
    // taken from the antiderivative's difference, came out as 1.2e6 for exp. Quadrature has the
    // truth; with the mean 3 standard deviations or more from the bound nearly all mass is on
    // it, where the box is exact in the limit, and the rules are held to 1e-3.
    struct Case {
        const char* glsl;
        double (*f)(double);
        double bound;
    };
    const Case cases[] = {
        {"return exp(min(x, 0.0));", [](double x) { return std::exp(std::min(x, 0.0)); }, 0.0},
        {"return sin(min(x, 0.5));", [](double x) { return std::sin(std::min(x, 0.5)); }, 0.5},
        {"return pow(clamp(x, 0.0, 1.0), 20.0);",
         [](double x) { return std::pow(std::clamp(x, 0.0, 1.0), 20.0); }, 1.0},
    };
    for (const Case& c : cases) {
        std::vector<std::pair<double, double>> points;
        for (const double above : {1.0, 1.4, 2.4, 3.0})  // 3 to 30 standard deviations
            for (const double v : {0.1, 0.01}) points.emplace_back(c.bound + above, v);
        for (const char* rules : {"blc", "li20", "li20:box"}) {
            INFO(c.glsl << " under " << rules);
            const auto got = blc::test::moments(c.glsl, rules, points);
            for (std::size_t i = 0; i < points.size(); ++i) {
                const auto [m, v] = points[i];
                const auto [mean, variance] =
                    blc::test::quadrature(c.f, m, std::sqrt(v), blc::test::at({c.bound}));
                INFO("m = " << m << ", v = " << v << ": " << got[i].first << ", " << got[i].second
                            << " vs " << mean << ", " << variance);
                CHECK(std::abs(got[i].first - mean) <= 1e-3);
                CHECK(std::abs(got[i].second - variance) <= 1e-3);
            }
        }
    }
}

TEST_CASE("Li et al.'s kernels stay within the range where the room to a bound is tiny",
          "[lavapipe]") {
    // li20 takes (-2x) x as a product of independent factors: at m = -1, v = 1e8 its mean is -2
    // and its spread 2e8, 2 from the bound 0 of its range (-inf, 0]. No truncated Gaussian fits,
    // and the box's near side, held to 1e-6 of the spread (350), reached past the bound: exp's
    // mean came out as the largest float. The kernel now keeps to the room, and exp of a value
    // at most 0 has its mean in [0, 1].
    const std::vector<std::pair<double, double>> points = {{-1.0, 1e8}, {3.0, 1e12}, {0.5, 1e30}};
    for (const char* rules : {"li20", "li20:box"}) {
        INFO(rules);
        const auto got = blc::test::moments("return exp(-2.0 * x * x);", rules, points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            INFO("m = " << points[i].first << ", v = " << points[i].second << ": " << got[i].first
                        << ", " << got[i].second);
            CHECK(got[i].first >= 0.0F);
            CHECK(got[i].first <= 1.0F);
            CHECK(got[i].second <= 1.0F);
        }
    }
}

TEST_CASE("the clamped-domain rules carry their truncated law's slope", "[lavapipe]") {
    // b = sin(x) lives on [-1, 1]. exp(b), sin(3 b) and (0.5 + 0.5 b)^20 take Rule #1's truncated
    // Gaussian of their argument's moments on its range where a bound is near, and their slope
    // is that law's Cov(f(B), B) / Var B (docs/correlation.md, "Slopes in the clamped domain").
    // The product b f(b) reads it: b's whole variance is shared (its residual, read by both
    // factors, has a normal of its own), so Cov(b, f(b)) = slope Var b. The reference fits the
    // truncated Gaussian in double and integrates by the midpoint rule; its premise, that a
    // truncated Gaussian has b's moments, is checked first.
    struct Case {
        const char* f;  // GLSL of b
        double scale,
            offset;  // the argument u = offset + scale b on [offset - scale, offset + scale]
        std::function<double(double)> ofArgument;
    };
    const std::vector<Case> cases = {
        {"exp(b)", 1.0, 0.0, [](double u) { return std::exp(u); }},
        {"sin(3.0 * b)", 3.0, 0.0, [](double u) { return std::sin(u); }},
        {"pow(0.5 + 0.5 * b, 20.0)", 0.5, 0.5, [](double u) { return std::pow(u, 20.0); }},
    };
    const std::vector<std::pair<double, double>> points = {
        {0.8, 0.05}, {1.0, 0.02}, {1.3, 0.02}, {-1.2, 0.05}, {0.3, 0.1}};
    for (const Case& c : cases) {
        INFO(c.f);
        const std::string f = c.f;
        const auto product =
            blc::test::moments("float b = sin(x); return b * " + f + ";", "blc", points);
        const auto alone = blc::test::moments("float b = sin(x); return " + f + ";", "blc", points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const auto [bm, bv] = halfSineMoments(points[i].first, points[i].second);
            const double m = 2.0 * bm - 1.0;  // b's moments from those of 0.5 + 0.5 b
            const double v = 4.0 * bv;
            const double um = c.offset + c.scale * m;
            const double uv = c.scale * c.scale * v;
            const TruncatedGaussian law =
                truncatedFit(um, uv, c.offset - c.scale, c.offset + c.scale);
            const double lawMean = law.expect([](double t) { return t; });
            const double lawVariance =
                law.expect([&](double t) { return (t - lawMean) * (t - lawMean); });
            INFO("x = " << points[i].first << ", v = " << points[i].second << ": u's moments " << um
                        << ", " << uv << ", the law's " << lawMean << ", " << lawVariance);
            REQUIRE(std::abs(lawMean - um) <= 1e-4 * std::sqrt(uv));
            REQUIRE(std::abs(lawVariance - uv) <= 1e-4 * uv);
            const double mean = law.expect(c.ofArgument);
            const double spread = std::sqrt(law.expect([&](double t) {
                const double d = c.ofArgument(t) - mean;
                return d * d;
            }));
            // Cov(u, f) over the scale of u
            const double covariance =
                law.expect([&](double t) { return (t - lawMean) * c.ofArgument(t); }) / c.scale;
            const double got = product[i].first - m * alone[i].first;
            INFO("f's mean " << alone[i].first << " vs " << mean << "; Cov(b, f) " << got << " vs "
                             << covariance << " (sd f " << spread << ")");
            CHECK(std::abs(got - covariance) <= 1e-2 * std::sqrt(v) * spread);
        }
    }
}
