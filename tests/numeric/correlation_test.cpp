// Correlated values on lavapipe (docs/correlation.md): products and sums of affine forms of the
// inputs against their closed forms; each rule's regression slope through the mean of x f(x)
// and the variance of f(x) + 2x against quadrature; correlated nonlinear terms of a 2-D input
// against 2-D quadrature; extreme inputs through correlated expressions.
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
using namespace blc::test;

// A point of a vec2 input: means and (unequal) variances of its two components.
using Point = Point2;
const std::vector<Point> kPoints = {
    {0.3, 0.7, 0.05, 0.02}, {-1.2, 2.5, 0.7, 1.3}, {4.0, -0.5, 2e-3, 0.3}, {0.0, 0.0, 1.0, 0.25}};

// An affine form c + gx x + gy y of the input.
struct Affine {
    double c, gx, gy;
    double mean(const Point& p) const { return c + gx * p.mx + gy * p.my; }
    double covariance(const Affine& o, const Point& p) const {
        return gx * o.gx * p.vx + gy * o.gy * p.vy;
    }
};

// a b for jointly Gaussian a, b (Isserlis).
std::pair<double, double> productMoments(const Affine& a, const Affine& b, const Point& p) {
    const double ma = a.mean(p);
    const double mb = b.mean(p);
    const double va = a.covariance(a, p);
    const double vb = b.covariance(b, p);
    const double c = a.covariance(b, p);
    return {ma * mb + c, ma * ma * vb + mb * mb * va + 2.0 * ma * mb * c + va * vb + c * c};
}

// The float rounding of a few operations on terms the size of the second moment: 1e-5 of the
// result's scale for the mean (the issue's bound), 1e-4 of the variance's.
void checkClose(const std::pair<double, double>& got, const std::pair<double, double>& expected) {
    const auto [mean, variance] = expected;
    INFO("mean " << got.first << " vs " << mean << ", variance " << got.second << " vs "
                 << variance);
    CHECK(std::abs(got.first - mean) <= 1e-5 * (std::abs(mean) + std::sqrt(variance)) + 1e-7);
    CHECK(std::abs(got.second - variance) <= 1e-4 * variance + 1e-9);
}

// E and Var of f(x, y) for the point's independent Gaussian components, by nested quadrature;
// `breaks` gives, for a fixed x, where f jumps in y.
std::pair<double, double> quadrature2(
    const std::function<double(double, double)>& f, const Point& p,
    const std::function<std::vector<double>(double, double, double)>& breaks) {
    auto inner = [&](double x) {
        return quadrature([&](double y) { return f(x, y); }, p.my, std::sqrt(p.vy),
                          [&](double lo, double hi) { return breaks(x, lo, hi); });
    };
    const auto [mean, unused] =
        quadrature([&](double x) { return inner(x).first; }, p.mx, std::sqrt(p.vx), none);
    const auto [secondMean, unused2] = quadrature(
        [&](double x) {
            const auto [m, v] = inner(x);
            return v + m * m;
        },
        p.mx, std::sqrt(p.vx), none);
    return {mean, std::max(secondMean - mean * mean, 0.0)};
}

}  // namespace

TEST_CASE("products and sums of affine forms are exact", "[lavapipe]") {
    struct Case {
        const char* body;
        std::function<std::pair<double, double>(const Point&)> exact;
    };
    const Affine a{1.0, 2.0, -0.5};
    const Affine b{0.0, 1.0, 3.0};
    const Affine x{0.0, 1.0, 0.5};
    const Affine oneMinusX{1.0, -1.0, -0.5};
    const Affine twoX{0.0, 2.0, 0.0};
    const Affine twoY{0.0, 0.0, 2.0};
    const Affine negX{0.0, -1.0, 0.0};
    const Affine px{0.0, 1.0, 0.0};
    const std::vector<Case> cases = {
        {"float a = 2.0 * p.x - 0.5 * p.y + 1.0; float b = p.x + 3.0 * p.y; return a * b;",
         [&](const Point& p) { return productMoments(a, b, p); }},
        {"float a = p.x + p.y; float b = p.x - p.y; return (a + b) * (a - b);",
         [&](const Point& p) { return productMoments(twoX, twoY, p); }},
        {"float x = p.x + 0.5 * p.y; return x * (1.0 - x);",
         [&](const Point& p) { return productMoments(x, oneMinusX, p); }},
        {"return (-p.x) * p.x;", [&](const Point& p) { return productMoments(negX, px, p); }},
        {"float a = 2.0 * p.x - 0.5 * p.y + 1.0; float b = p.x + 3.0 * p.y; "
         "return 0.5 * a - b + a;",
         [&](const Point& p) {
             const Affine sum{1.5 * a.c - b.c, 1.5 * a.gx - b.gx, 1.5 * a.gy - b.gy};
             return std::pair{sum.mean(p), sum.covariance(sum, p)};
         }},
        {"vec2 q = vec2(p.x + p.y, 2.0 * p.x - p.y); return dot(q, vec2(0.5, -1.5)) - q.y;",
         [&](const Point& p) {
             const Affine d{0.0, 0.5 - 1.5 * 2.0 - 2.0, 0.5 + 1.5 + 1.0};
             return std::pair{d.mean(p), d.covariance(d, p)};
         }},
    };
    for (const Case& c : cases) {
        INFO(c.body);
        const auto got = moments2(c.body, "blc", kPoints);
        for (std::size_t i = 0; i < kPoints.size(); ++i) {
            const Point& p = kPoints[i];
            INFO("point " << p.mx << ", " << p.my << ", " << p.vx << ", " << p.vy);
            checkClose(got[i], c.exact(p));
        }
    }
}

TEST_CASE("correlated nonlinear terms agree with 2-D quadrature", "[lavapipe]") {
    // Exact for jointly Gaussian inputs by Stein's lemma: Cov(f(u), b) = E[f'(u)] Cov(u, b) for
    // affine u and b, and likewise for max and step of two affine values. Only the means where
    // the rule's variance of a product of non-Gaussian factors is approximate.
    struct Case {
        const char* body;
        std::function<double(double, double)> f;
        bool varianceExact;
    };
    const std::vector<Case> cases = {
        {"float u = p.x + 0.5 * p.y; return sin(u) + (p.x - 0.3 * p.y);",
         [](double x, double y) { return std::sin(x + 0.5 * y) + (x - 0.3 * y); }, true},
        {"float u = p.x + 0.5 * p.y; return 0.5 * u + cos(u);",
         [](double x, double y) { return 0.5 * (x + 0.5 * y) + std::cos(x + 0.5 * y); }, true},
        {"return max(p.x, p.y) + p.x;", [](double x, double y) { return std::max(x, y) + x; },
         true},
        {"float u = p.x + 0.5 * p.y; return exp(0.3 * u) * (p.y - p.x);",
         [](double x, double y) { return std::exp(0.3 * (x + 0.5 * y)) * (y - x); }, false},
        {"return step(p.y, p.x) * p.x;", [](double x, double y) { return x >= y ? x : 0.0; },
         false},
    };
    for (const Case& c : cases) {
        INFO(c.body);
        const auto got = moments2(c.body, "blc", kPoints);
        for (std::size_t i = 0; i < kPoints.size(); ++i) {
            const Point& p = kPoints[i];
            INFO("point " << p.mx << ", " << p.my << ", " << p.vx << ", " << p.vy);
            const auto breaks = [](double x, double, double) { return std::vector<double>{x}; };
            const auto [mean, variance] = quadrature2(c.f, p, breaks);
            INFO("mean " << got[i].first << " vs " << mean << ", variance " << got[i].second
                         << " vs " << variance);
            // The float rounding of the closed forms and of the erf approximation (1.5e-7).
            const double scale = std::abs(mean) + std::sqrt(variance);
            CHECK(std::abs(got[i].first - mean) <= 2e-5 * scale + 1e-6);
            if (c.varianceExact)
                CHECK(std::abs(got[i].second - variance) <= 1e-4 * variance + 1e-6);
        }
    }
}

TEST_CASE("the checker of correlated coordinates is far nearer quadrature than independence",
          "[lavapipe]") {
    // The flat checkerboard's pattern on coordinates that share both inputs, as the camera makes
    // them: the linear parts give E[sq q] a covariance that independence leaves out. Not exact
    // (the Bernoulli factors are not Gaussian, so the covariance is its linear part), so compared
    // by the error of each set.
    const std::string body =
        "float u = 0.5 * p.x + 0.25 * p.y; float v = 0.5 * p.y - 0.125 * p.x;"
        "float sq = step(0.5, fract(u)); float q = step(0.5, fract(v));"
        "return sq * q + (1.0 - sq) * (1.0 - q);";
    auto f = [](double x, double y) {
        const double u = 0.5 * x + 0.25 * y;
        const double v = 0.5 * y - 0.125 * x;
        const double sq = u - std::floor(u) >= 0.5 ? 1.0 : 0.0;
        const double q = v - std::floor(v) >= 0.5 ? 1.0 : 0.0;
        return sq * q + (1.0 - sq) * (1.0 - q);
    };
    // For a fixed x, u and v jump at the y where 2u or 2v is an integer.
    auto breaks = [](double x, double lo, double hi) {
        std::vector<double> points;
        for (double k = std::ceil(2.0 * (0.5 * x + 0.25 * lo)); k <= 2.0 * (0.5 * x + 0.25 * hi);
             k += 1.0)
            points.push_back((0.5 * k - 0.5 * x) / 0.25);
        for (double k = std::ceil(2.0 * (0.5 * lo - 0.125 * x)); k <= 2.0 * (0.5 * hi - 0.125 * x);
             k += 1.0)
            points.push_back((0.5 * k + 0.125 * x) / 0.5);
        return points;
    };
    // Near the corner (u, v) = (1/2, 1/2) at p = (4/9, 10/9), where both factors are uncertain,
    // and within one cell of fract, so that fract and step are exact and the product is left.
    const std::vector<Point> points = {{0.444, 1.111, 0.01, 0.04},
                                       {0.5, 1.0, 0.02, 0.03},
                                       {0.35, 1.25, 0.01, 0.02},
                                       {0.6, 1.05, 0.005, 0.05}};
    const auto correlated = moments2(body, "blc", points);
    const auto independent = moments2(body, "blc:independent", points);
    double errorCorrelated = 0.0;
    double errorIndependent = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double mean = quadrature2(f, points[i], breaks).first;
        UNSCOPED_INFO("point " << i << ": " << correlated[i].first << " and "
                               << independent[i].first << " vs " << mean);
        errorCorrelated += std::pow(correlated[i].first - mean, 2);
        errorIndependent += std::pow(independent[i].first - mean, 2);
    }
    INFO("rms error " << std::sqrt(errorCorrelated / 4) << " against independence's "
                      << std::sqrt(errorIndependent / 4));
    CHECK(errorCorrelated < 0.25 * errorIndependent);  // half the rms error at most
}

namespace {

// Where the periodic steps below jump.
std::vector<double> scaledIntegers(double lo, double hi, double period, double offset) {
    std::vector<double> points;
    for (double k = std::ceil((lo - offset) / period); k * period + offset <= hi; k += 1.0)
        points.push_back(k * period + offset);
    return points;
}
std::vector<double> halves(double lo, double hi) { return scaledIntegers(lo, hi, 0.5, 0.0); }
std::vector<double> quarters(double lo, double hi) {
    std::vector<double> points = scaledIntegers(lo, hi, 1.0, 0.0);
    for (const double q : scaledIntegers(lo, hi, 1.0, 0.25)) points.push_back(q);
    return points;
}
std::vector<double> multiplesOfPi(double lo, double hi) {
    return scaledIntegers(lo, hi, std::numbers::pi, 0.0);
}
std::vector<double> cosineCrossings(double lo, double hi) {
    const double a = std::acos(0.3);
    std::vector<double> points = scaledIntegers(lo, hi, 2.0 * std::numbers::pi, a);
    for (const double q : scaledIntegers(lo, hi, 2.0 * std::numbers::pi, -a)) points.push_back(q);
    return points;
}

// A function of x through fract: its body in GLSL, the same in double, where it jumps or kinks.
struct FractCase {
    const char* glsl;
    std::function<double(double)> f;
    Breaks breaks;
};
double fractOf(double x) { return x - std::floor(x); }

// Means on both sides of the integers and near one, variances from well within one period to
// many, and on both sides of 1/8 of a period, where the runtime turns from the periods' sums to
// Fourier series.
std::vector<std::pair<double, double>> fractPoints() {
    std::vector<std::pair<double, double>> points;
    for (const double m : {-2.7, -0.5, 0.0, 0.3, 0.98, 3.7})
        for (const double v : {1e-6, 1e-3, 0.0144, 0.0169, 0.05, 0.3, 1.0, 4.0, 1e2})
            points.emplace_back(static_cast<float>(m), static_cast<float>(v));
    return points;
}

// blc's moments of `glsl` (of float shade(float x)) at the points against quadrature of f, within
// the float rounding of terms the size of f's second moment (as bandlimit_test's checkExact).
void checkExactly(const char* glsl, const std::function<double(double)>& f, const Breaks& breaks,
                  const std::vector<std::pair<double, double>>& points) {
    INFO(glsl);
    const auto got = moments(glsl, "blc", points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto [m, v] = points[i];
        const auto [mean, variance] = quadrature(f, m, std::sqrt(v), breaks);
        INFO("m = " << m << ", v = " << v << ": " << got[i].first << ", " << got[i].second << " vs "
                    << mean << ", " << variance);
        const double second = variance + mean * mean;
        CHECK(std::abs(got[i].first - mean) <= 2e-5 * (1.0 + std::sqrt(second)));
        CHECK(std::abs(got[i].second - variance) <= 4e-5 * (1.0 + second));
    }
}

}  // namespace

TEST_CASE("a step of a periodic function is exactly the probability of its intervals",
          "[lavapipe]") {
    // blc integrates step(c, f(x)) for a periodic f against x's Gaussian itself: exact, as the
    // closed forms of bandlimit_test's checkExact (within the erf approximation and rounding).
    struct Case {
        const char* glsl;
        std::function<double(double)> f;
        Breaks breaks;
    };
    const std::vector<Case> cases = {
        {"return step(0.5, fract(x));",
         [](double x) { return x - std::floor(x) >= 0.5 ? 1.0 : 0.0; }, halves},
        {"return step(fract(x), 0.25);",
         [](double x) { return x - std::floor(x) <= 0.25 ? 1.0 : 0.0; }, quarters},
        {"return 1.0 - step(sin(x), 0.0);", [](double x) { return std::sin(x) > 0.0 ? 1.0 : 0.0; },
         multiplesOfPi},
        {"return step(0.3, cos(x));", [](double x) { return std::cos(x) >= 0.3 ? 1.0 : 0.0; },
         cosineCrossings},
    };
    std::vector<std::pair<double, double>> points;
    for (const double m : {-2.7, -0.5, 0.0, 0.3, 1.0, 3.7})
        for (const double v : {1e-6, 1e-2, 0.0144, 0.0169, 0.05, 0.3, 1.0, 1e2})
            points.emplace_back(static_cast<float>(m), static_cast<float>(v));
    for (const Case& c : cases) checkExactly(c.glsl, c.f, c.breaks, points);
}

TEST_CASE("the square of an affine function of fract is exact", "[lavapipe]") {
    // x * x and fma(x, x, c) for x = a fract(t) + b (or a mod(t, c) + b), integrated over t's
    // periods: exact up to the rounding of terms the size of x^4 (the circles' squared distances,
    // cut at the cell's edge).
    const auto fract = fractOf;
    const std::vector<FractCase> cases = {
        {"float d = fract(x) * 20.0 - 10.0; return d * d;",
         [&](double x) { return std::pow(fract(x) * 20.0 - 10.0, 2); }, integers},
        {"float d = 3.0 - 2.0 * fract(x); return fma(d, d, 0.5);",
         [&](double x) { return std::pow(3.0 - 2.0 * fract(x), 2) + 0.5; }, integers},
        {"float d = mod(x + 0.5, 2.0) - 1.0; return d * d;",
         [&](double x) { return std::pow(2.0 * fract(0.5 * (x + 0.5)) - 1.0, 2); },
         [](double lo, double hi) { return scaledIntegers(lo, hi, 2.0, -0.5); }},
        {"float d = -(fract(x * 0.5 + 0.1) + 0.25); return d * d;",
         [&](double x) { return std::pow(fract(x * 0.5 + 0.1) + 0.25, 2); },
         [](double lo, double hi) { return scaledIntegers(lo, hi, 2.0, -0.2); }},
        // A squared length, component by component: the varying one through the vector's
        // construction, a vector fract's deterministic component exactly its square.
        {"vec3 d = vec3(fract(x) * 2.0 - 1.0, 0.5, -1.0); return dot(d, d);",
         [&](double x) { return std::pow(fract(x) * 2.0 - 1.0, 2) + 1.25; }, integers},
        {"vec2 c = fract(vec2(x, 0.25)) - 0.5; return dot(c, c);",
         [&](double x) { return std::pow(fract(x) - 0.5, 2) + 0.0625; }, integers},
    };
    for (const FractCase& c : cases) checkExactly(c.glsl, c.f, c.breaks, fractPoints());
}

TEST_CASE("abs of an affine function of fract is exact, and so is its slope", "[lavapipe]") {
    // |a fract(t) + b| integrated over t's periods: the triangle wave of repeated boxes
    // (abs(mod(t, 2) - 1), through mod and a vector's components written one by one), a
    // sawtooth with a kink (abs(fract(x) - 0.3)) and one of one sign; exact as the square of
    // fract is, up to the rounding of terms the size of the second moment. The slope through
    // E[x f] = m E[f] + beta v against quadrature, within the same rounding of x f's terms.
    // (The reference takes a jump's side one ulp inside it, which an addition after the scaling
    // can round away: the vector case is a triangle wave, continuous, for that reason.)
    const auto fract = fractOf;
    const std::vector<FractCase> cases = {
        {"return abs(mod(x + 1.0, 2.0) - 1.0);",
         [&](double x) { return std::abs(2.0 * fract(0.5 * (x + 1.0)) - 1.0); }, integers},
        {"vec3 r = vec3(x, 0.5, 3.0 * x); r.xz = mod(r.xz + 1.0, 2.0) - 1.0;"
         " vec3 d = abs(r - vec3(0.0, 0.2, 0.0)); return d.x + d.y;",
         [&](double x) { return std::abs(2.0 * fract(0.5 * (x + 1.0)) - 1.0) + 0.3; }, integers},
        {"return abs(fract(x) - 0.3);", [&](double x) { return std::abs(fract(x) - 0.3); },
         [](double lo, double hi) {
             std::vector<double> points = scaledIntegers(lo, hi, 1.0, 0.0);
             for (const double q : scaledIntegers(lo, hi, 1.0, 0.3)) points.push_back(q);
             return points;
         }},
        {"return abs(-2.0 * fract(0.5 * x + 0.1) - 0.25);",
         [&](double x) { return 2.0 * fract(0.5 * x + 0.1) + 0.25; },
         [](double lo, double hi) { return scaledIntegers(lo, hi, 2.0, -0.2); }},
    };
    const std::vector<std::pair<double, double>> points = fractPoints();
    for (const FractCase& c : cases) {
        checkExactly(c.glsl, c.f, c.breaks, points);
        std::string body = c.glsl;
        const std::size_t last = body.rfind("return ");
        body = body.substr(0, last) + "float f = " + body.substr(last + 7) + " return x * f;";
        INFO(body);
        const auto product = moments(body, "blc", points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const auto [m, v] = points[i];
            const double s = std::sqrt(v);
            const double expected =
                quadrature([&](double x) { return x * c.f(x); }, m, s, c.breaks).first;
            const auto [fm, fv] = quadrature(c.f, m, s, c.breaks);
            INFO("m = " << m << ", v = " << v << ": E[x f] " << product[i].first << " vs "
                        << expected);
            CHECK(std::abs(product[i].first - expected) <=
                  4e-5 * (1.0 + std::sqrt(fv + fm * fm)) * (std::abs(m) + s + 1.0));
        }
    }
}

TEST_CASE("a squared length counts its components' covariances", "[lavapipe]") {
    // x . x of a Gaussian x of covariance S: E = |m|^2 + tr S and Var = 4 m . S m + 2 tr(S^2),
    // exactly. Components correlated through their linear parts: q = (x + y, x - 2y) and
    // d = p - p.yx, whose components are each other's negation.
    const std::vector<Point> points = {
        {0.3, 0.7, 0.05, 0.02}, {-1.2, 2.5, 0.7, 1.3}, {0.5, 0.5, 0.25, 0.25}};
    struct Case {
        const char* body;
        std::array<double, 4> map;  // the vector's components as (a x + b y, c x + d y)
    };
    const std::vector<Case> cases = {
        {"vec2 q = vec2(p.x + p.y, p.x - 2.0 * p.y); return dot(q, q);", {1.0, 1.0, 1.0, -2.0}},
        {"vec2 d = p - p.yx; return dot(d, d);", {1.0, -1.0, -1.0, 1.0}}};
    for (const Case& c : cases) {
        INFO(c.body);
        const auto got = moments2(c.body, "blc", points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const Point& p = points[i];
            const auto [a, b, cc, d] = c.map;
            const double m0 = a * p.mx + b * p.my;
            const double m1 = cc * p.mx + d * p.my;
            const double s00 = a * a * p.vx + b * b * p.vy;
            const double s11 = cc * cc * p.vx + d * d * p.vy;
            const double s01 = a * cc * p.vx + b * d * p.vy;
            const double mean = m0 * m0 + m1 * m1 + s00 + s11;
            const double variance = 4.0 * (m0 * m0 * s00 + 2.0 * m0 * m1 * s01 + m1 * m1 * s11) +
                                    2.0 * (s00 * s00 + 2.0 * s01 * s01 + s11 * s11);
            checkClose(got[i], {mean, variance});
        }
    }
    // distance(a, b) is the length of a - b, and a float's length and distance are abs of it
    // and of the difference: the folded normal, exact.
    const auto lengths = moments2("return length(p - vec2(0.3, 0.7));", "blc", points);
    const auto distances = moments2("return distance(vec2(0.3, 0.7), p);", "blc", points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        CHECK(distances[i].first == Approx(lengths[i].first).epsilon(1e-6));
        CHECK(distances[i].second == Approx(lengths[i].second).epsilon(1e-5));
    }
    const std::vector<Point> scalar = {{0.3, 0.0, 0.04, 0.0}, {0.1, 0.0, 1.0, 0.0}};
    const auto folded = moments2("return length(p.x - 0.3);", "blc", scalar);
    const auto across = moments2("return distance(0.3, p.x);", "blc", scalar);
    for (std::size_t i = 0; i < scalar.size(); ++i)
        for (const auto& got : {folded[i], across[i]})
            checkClose(got, quadrature([](double x) { return std::abs(x - 0.3); }, scalar[i].mx,
                                       std::sqrt(scalar[i].vx), at({0.3})));
}

TEST_CASE("cross, reflect and faceforward are exact where one vector is deterministic",
          "[lavapipe]") {
    // With one vector deterministic cross is linear in the other, w . cross(a, b) = a . (b x w),
    // and with n deterministic reflect in i, w . reflect(i, n) = i . (w - 2 (n . w) n). For
    // a = i = (x, y, 1) the mean is that form at the means, the variance its x and y
    // coefficients squared times vx and vy.
    const std::vector<Point> points = {
        {0.3, 0.7, 0.05, 0.02}, {-1.2, 2.5, 0.7, 1.3}, {0.5, 0.5, 0.25, 0.25}};
    const std::array<double, 3> b = {0.2, -0.5, 0.7};
    const std::array<double, 3> w = {1.0, 2.0, 3.0};
    const std::array<double, 3> n = {1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0};
    const double nw = n[0] * w[0] + n[1] * w[1] + n[2] * w[2];
    struct Case {
        const char* body;
        std::array<double, 3> form;  // the coefficients of (x, y, 1)
    };
    const std::vector<Case> cases = {
        {"return dot(cross(vec3(p, 1.0), vec3(0.2, -0.5, 0.7)), vec3(1.0, 2.0, 3.0));",
         {b[1] * w[2] - b[2] * w[1], b[2] * w[0] - b[0] * w[2], b[0] * w[1] - b[1] * w[0]}},
        {"return dot(cross(vec3(0.2, -0.5, 0.7), vec3(p, 1.0)), vec3(1.0, 2.0, 3.0));",
         {b[2] * w[1] - b[1] * w[2], b[0] * w[2] - b[2] * w[0], b[1] * w[0] - b[0] * w[1]}},
        {"return dot(reflect(vec3(p, 1.0), vec3(1.0, 2.0, 2.0) / 3.0), vec3(1.0, 2.0, 3.0));",
         {w[0] - 2.0 * nw * n[0], w[1] - 2.0 * nw * n[1], w[2] - 2.0 * nw * n[2]}}};
    for (const Case& c : cases) {
        INFO(c.body);
        const auto got = moments2(c.body, "blc", points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const Point& p = points[i];
            const auto [fx, fy, f1] = c.form;
            checkClose(got[i], {fx * p.mx + fy * p.my + f1, fx * fx * p.vx + fy * fy * p.vy});
        }
    }
    // reflect of an i with a residual (sin(x) carries part of its variance outside its linear
    // part) about a deterministic n, per component (the representation takes residuals of
    // different components as independent, so a sum of the components would not be exact):
    // for i = (sin x, y, 1), reflect_k = sum_j M_kj i_j with M = I - 2 n n^T, of mean
    // M_k0 E sin x + M_k1 m_y + M_k2 and variance M_k0^2 Var sin x + M_k1^2 vy.
    const char* const components[] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
        const auto reflected = moments2(
            std::string("return reflect(vec3(sin(p.x), p.y, 1.0), vec3(1.0, 2.0, 2.0) / 3.0).") +
                components[k] + ";",
            "blc", points);
        auto m = [&](int j) { return (k == j ? 1.0 : 0.0) - 2.0 * n[k] * n[j]; };
        for (std::size_t i = 0; i < points.size(); ++i) {
            const Point& p = points[i];
            const double sinMean = std::sin(p.mx) * std::exp(-0.5 * p.vx);
            const double sinVariance =
                0.5 - 0.5 * std::cos(2.0 * p.mx) * std::exp(-2.0 * p.vx) - sinMean * sinMean;
            checkClose(reflected[i], {m(0) * sinMean + m(1) * p.my + m(2),
                                      m(0) * m(0) * sinVariance + m(1) * m(1) * p.vy});
        }
    }
    // faceforward(n, i, nref) with n deterministic is n times 2c - 1, c = [nref . i < 0], a
    // Bernoulli of the normal probability of the affine nref . i: E = (2P - 1) n,
    // Var = 4 P (1 - P) n^2.
    const auto faced =
        moments2("return faceforward(vec3(0.0, 0.0, 2.0), vec3(p, -0.5), vec3(0.3, 0.4, 1.0)).z;",
                 "blc", points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Point& p = points[i];
        const double d = 0.3 * p.mx + 0.4 * p.my - 0.5;
        const double P = normalCdf(-d / std::sqrt(0.09 * p.vx + 0.16 * p.vy));
        checkClose(faced[i], {2.0 * (2.0 * P - 1.0), 16.0 * P * (1.0 - P)});
    }
    // Both vectors varying: cross((x, y, 1), (y, 1, x)) = (xy - 1, y - x^2, x - y^2), each
    // component exact by Isserlis (its two terms independent or one constant).
    const std::string cross = "cross(vec3(p, 1.0), vec3(p.y, 1.0, p.x))";
    const auto xs = moments2("return " + cross + ".x;", "blc", points);
    const auto ys = moments2("return " + cross + ".y;", "blc", points);
    const auto zs = moments2("return " + cross + ".z;", "blc", points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Point& p = points[i];
        INFO("point " << p.mx << ", " << p.my << ", " << p.vx << ", " << p.vy);
        checkClose(xs[i],
                   {p.mx * p.my - 1.0, p.mx * p.mx * p.vy + p.my * p.my * p.vx + p.vx * p.vy});
        checkClose(ys[i], {p.my - p.mx * p.mx - p.vx,
                           p.vy + 4.0 * p.mx * p.mx * p.vx + 2.0 * p.vx * p.vx});
        checkClose(zs[i], {p.mx - p.my * p.my - p.vy,
                           p.vx + 4.0 * p.my * p.my * p.vy + 2.0 * p.vy * p.vy});
    }
}

TEST_CASE("refract is 0 past the critical angle and nearer quadrature than the original",
          "[lavapipe]") {
    // w . refract(i, n, 1.3) for i = (x, 0.3, -1) and n = (0.6, 0, 0.8): d = n . i = 0.6 x - 0.8,
    // totally reflected (0) for |d| < 0.639, x in (0.268, 2.398). Past the critical angle, 0
    // within 0.01; away from it, within 0.03 of quadrature, the error of taking k, a quadratic of
    // d, for a normal at these spreads; across it, where the pixel holds both, within a fifth of
    // the unfiltered shader's error (which is 0.5 to 2.6 there).
    const double eta = 1.3;
    const std::array<double, 3> w = {1.0, 2.0, 0.5};
    const auto refracted = [&](double x) {
        const std::array<double, 3> i = {x, 0.3, -1.0};
        const std::array<double, 3> n = {0.6, 0.0, 0.8};
        const double d = n[0] * i[0] + n[2] * i[2];
        const double k = 1.0 - eta * eta * (1.0 - d * d);
        if (k < 0.0) return 0.0;
        double sum = 0.0;
        for (int c = 0; c < 3; ++c) sum += w[c] * (eta * i[c] - (eta * d + std::sqrt(k)) * n[c]);
        return sum;
    };
    const double edge = std::sqrt(1.0 - 1.0 / (eta * eta));
    const Breaks critical = at({(0.8 - edge) / 0.6, (0.8 + edge) / 0.6});
    struct Case {
        double m, v;
        enum { Reflected, Away, Across } where;
    };
    const std::vector<Case> cases = {{1.0, 0.01, Case::Reflected}, {1.3, 0.05, Case::Reflected},
                                     {-1.0, 0.01, Case::Away},     {-0.5, 0.1, Case::Away},
                                     {3.5, 0.05, Case::Away},      {0.27, 0.01, Case::Across},
                                     {2.4, 0.05, Case::Across},    {0.1, 0.04, Case::Across}};
    std::vector<std::pair<double, double>> points;
    for (const Case& c : cases) points.emplace_back(c.m, c.v);
    const auto got = moments(
        "return dot(refract(vec3(x, 0.3, -1.0), vec3(0.6, 0.0, 0.8), 1.3), vec3(1.0, 2.0, 0.5));",
        "blc", points);
    for (std::size_t j = 0; j < cases.size(); ++j) {
        const Case& c = cases[j];
        const double mean = quadrature(refracted, c.m, std::sqrt(c.v), critical).first;
        INFO("m = " << c.m << ", v = " << c.v << ": " << got[j].first << " vs " << mean
                    << ", the original " << refracted(c.m));
        if (c.where == Case::Reflected) CHECK(std::abs(got[j].first) <= 0.01);
        if (c.where == Case::Away) CHECK(std::abs(got[j].first - mean) <= 0.03);
        if (c.where == Case::Across)
            CHECK(std::abs(got[j].first - mean) <= 0.2 * std::abs(refracted(c.m) - mean));
        CHECK(got[j].second >= 0.0F);
    }
}

TEST_CASE("x^q of a max is its point mass and the normal above the cut", "[lavapipe]") {
    // max(u, c) holds u's mass below c at c; x^q over the rest of the normal is
    // blc_power_cov's Gauss-Legendre panels (6 nodes each), whose error at x^q's singularity at
    // 0 (sqrt(max(x - 0.5, 0)), pow(max(0, x), 0.7)) is at most 2.2e-4 of the scale of x^q on
    // this grid, 8e-5 of its square on the variance: checked within 4e-4 and 2e-4. The slope
    // through E[x f] and Var(f + 2x), as in the slope test.
    struct Case {
        const char* f;
        std::function<double(double)> reference;
        double cut;
    };
    const std::vector<Case> cases = {
        {"sqrt(max(x - 0.5, 0.0))", [](double x) { return std::sqrt(std::max(x - 0.5, 0.0)); },
         0.5},
        {"pow(max(x, 0.2), 3.0)", [](double x) { return std::pow(std::max(x, 0.2), 3.0); }, 0.2},
        {"pow(max(0.0, x), 0.7)", [](double x) { return std::pow(std::max(x, 0.0), 0.7); }, 0.0},
    };
    std::vector<std::pair<double, double>> points;
    for (const double m : {-0.5, 0.0, 0.2, 0.45, 0.5, 0.6, 1.5})
        for (const double v : {1e-4, 0.01, 0.3})
            points.emplace_back(static_cast<float>(m), static_cast<float>(v));
    for (const Case& c : cases) {
        INFO(c.f);
        const std::string f = c.f;
        const auto got = moments("return " + f + ";", "blc", points);
        const auto product = moments("return x * " + f + ";", "blc", points);
        const auto sum = moments("return " + f + " + 2.0 * x;", "blc", points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const auto [m, v] = points[i];
            INFO("m = " << m << ", v = " << v);
            const double s = std::sqrt(v);
            const Breaks breaks = at({c.cut});
            const auto [fm, fv] = quadrature(c.reference, m, s, breaks);
            const double xf =
                quadrature([&](double x) { return x * c.reference(x); }, m, s, breaks).first;
            const double sumVariance =
                quadrature([&](double x) { return c.reference(x) + 2.0 * x; }, m, s, breaks).second;
            INFO("E " << got[i].first << " vs " << fm << ", Var " << got[i].second << " vs " << fv
                      << "; E[x f] " << product[i].first << " vs " << xf << "; Var(f + 2x) "
                      << sum[i].second << " vs " << sumVariance);
            const double scale = 1.0 + std::abs(fm) + std::sqrt(fv);
            CHECK(std::abs(got[i].first - fm) <= 4e-4 * scale);
            CHECK(std::abs(got[i].second - fv) <= 2e-4 * scale * scale);
            CHECK(std::abs(product[i].first - xf) <= 4e-4 * (std::abs(m) + s) * scale);
            const double sumScale = scale + 2.0 * (std::abs(m) + s);
            CHECK(std::abs(sum[i].second - sumVariance) <= 2e-4 * sumScale * sumScale);
        }
    }
}

TEST_CASE("a divisor piled against its lower bound, and a quotient sharing its residual",
          "[lavapipe]") {
    // x * x + c for a centred x is c plus a Gamma(1/2) law and dot(q, q) + c of a centred q
    // with equal variances c plus an exponential: the laws blc_bounded_reciprocal_moments takes
    // for them (from their mean and variance alone), so that 1 / (x * x + c) is exact up to its
    // Gauss-Legendre panels and the E1 approximation: checked within 3e-4 of the mean and 1e-3
    // of the second moment (the panels' bound; the box kernel before was 56% below the mean at
    // v = 1). (x * x + 0.3) / (x * x + 0.1) reads x * x's residual twice, as two fmas of one
    // product (analysis/shared_residuals.hpp): with it counted, and the reciprocal's slope that
    // of its own law, the quotient's mean is 1 + 0.2 E[1 / (x * x + 0.1)] exactly, here against
    // quadrature and, where the divisor's law is only a two-moment fit, against that identity
    // within float rounding (2e-6 of its terms).
    const auto reciprocal = [](double c) { return [c](double x) { return 1.0 / (x * x + c); }; };
    const auto ratio = [](double x) { return (x * x + 0.3) / (x * x + 0.1); };
    const auto checkExact = [](const std::pair<double, double>& got,
                               const std::pair<double, double>& exact) {
        INFO("mean " << got.first << " vs " << exact.first << ", variance " << got.second << " vs "
                     << exact.second);
        const double second = exact.second + exact.first * exact.first;
        CHECK(std::abs(got.first - exact.first) <= 3e-4 * exact.first);
        CHECK(std::abs(got.second - exact.second) <= 1e-3 * second);
    };
    std::vector<std::pair<double, double>> centred;
    for (const double v : {0.01, 0.1, 1.0, 10.0}) centred.emplace_back(0.0, v);
    for (const double c : {0.1, 1.0}) {
        const std::string divisor = "(x * x + " + std::to_string(c) + ")";
        const auto got = moments("return 1.0 / " + divisor + ";", "blc", centred);
        for (std::size_t i = 0; i < centred.size(); ++i) {
            INFO("1 / " << divisor << " at v = " << centred[i].second);
            checkExact(got[i], quadrature(reciprocal(c), 0.0, std::sqrt(centred[i].second), none));
        }
    }
    const auto quotients = moments("return (x * x + 0.3) / (x * x + 0.1);", "blc", centred);
    for (std::size_t i = 0; i < centred.size(); ++i) {
        INFO("the quotient at v = " << centred[i].second);
        const auto [mean, unused] = quadrature(ratio, 0.0, std::sqrt(centred[i].second), none);
        CHECK(std::abs(quotients[i].first - mean) <= 0.2 * 3e-4 * mean);
    }
    const std::vector<std::pair<double, double>> offCentre = {
        {0.3, 0.01}, {0.3, 0.1}, {1.0, 0.1}, {2.0, 1.0}, {0.0, 0.5}};
    const auto divided = moments("return (x * x + 0.3) / (x * x + 0.1);", "blc", offCentre);
    const auto inverse = moments("return 1.0 / (x * x + 0.1);", "blc", offCentre);
    for (std::size_t i = 0; i < offCentre.size(); ++i) {
        INFO("m = " << offCentre[i].first << ", v = " << offCentre[i].second << ": "
                    << divided[i].first << " vs 1 + 0.2 * " << inverse[i].first);
        const double mean = offCentre[i].first * offCentre[i].first + offCentre[i].second + 0.3;
        CHECK(std::abs(divided[i].first - (1.0 + 0.2 * inverse[i].first)) <=
              2e-6 * (1.0 + mean * inverse[i].first));
    }
    const std::vector<Point> equal = {
        {0.3, 0.7, 0.01, 0.01}, {0.3, 0.7, 0.1, 0.1}, {0.3, 0.7, 1.0, 1.0}};
    const auto plane =
        moments2("vec2 q = p - vec2(0.3, 0.7); return 1.0 / (dot(q, q) + 0.1);", "blc", equal);
    for (std::size_t i = 0; i < equal.size(); ++i) {
        INFO("1 / (dot(q, q) + 0.1) at v = " << equal[i].vx);
        const auto f = [](double x, double y) {
            return 1.0 / ((x - 0.3) * (x - 0.3) + (y - 0.7) * (y - 0.7) + 0.1);
        };
        checkExact(plane[i], quadrature2(f, equal[i], [](double, double, double) {
                       return std::vector<double>{};
                   }));
    }
}

TEST_CASE("a sphere tracer whose rays all stop at one step counts that step", "[lavapipe]") {
    // A ray per point p towards a sphere blended into a floor by a smooth minimum, traced until
    // it is within 0.002 of the surface; it returns the steps and the distance. At these points
    // every ray within 5 standard deviations takes the same number of steps (checked here in
    // double on an 11 x 11 grid), so the mean count is that number to within 12 P(|z| > 5) <
    // 1e-5, and the distance is smooth (2-D quadrature). Each step's distance has a residual
    // (the smooth minimum's clamp and its h (1 - h)) that the next step's select reads in both
    // arms. With normals of their own for 16 of the trace's 21 such residuals the count is exact
    // to float rounding; with 4 (the cap before) it was 7.007 at the second point, the later
    // distances wide enough to go on past the surface (docs/correlation.md, "Shared residuals").
    const auto trace = [](double px, double py) {
        const double n = std::sqrt(px * px + py * py + 1.0);
        const std::array<double, 3> rd = {px / n, py / n, 1.0 / n};
        double t = 0.0;
        int steps = 0;
        for (; steps < 12; ++steps) {
            const double x = rd[0] * t, y = rd[1] * t, z = rd[2] * t - 3.0;
            const double sphere = std::sqrt(x * x + y * y + z * z) - 1.0;
            const double floor = y + 1.0;
            const double h = std::clamp(0.5 + 0.5 * (floor - sphere) / 0.5, 0.0, 1.0);
            const double d = floor + (sphere - floor) * h - 0.5 * h * (1.0 - h);
            if (d < 0.002) break;
            t += d;
        }
        return std::pair{steps, t};
    };
    const std::string source = R"(
        float smin(float a, float b, float k) {
            float h = clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
            return mix(b, a, h) - k * h * (1.0 - h);
        }
        vec2 shade(vec2 p) {
            vec3 rd = normalize(vec3(p, 1.0));
            float t = 0.0;
            float steps = 0.0;
            for (int i = 0; i < 12; ++i) {
                vec3 q = rd * t;
                float d = smin(length(q - vec3(0.0, 0.0, 3.0)) - 1.0, q.y + 1.0, 0.5);
                if (d < 0.002) break;
                t += d;
                steps += 1.0;
            }
            return vec2(steps, t);
        })";
    const std::vector<Point> points = {
        {0.1, -0.15, 1.6e-5, 1.6e-5}, {0.0, -0.25, 4e-6, 4e-6}, {-0.1, -0.2, 4e-6, 4e-6}};
    const std::array<int, 3> expected = {5, 7, 6};
    std::vector<float> inputs;
    for (const Point& p : points)
        for (const double x : {p.mx, p.my, p.vx, p.vy}) inputs.push_back(static_cast<float>(x));
    const std::vector<float> values =
        evaluateOrFail(compileSourceOrFail(source, bandlimited()), inputs);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Point& p = points[i];
        for (int a = -5; a <= 5; ++a)
            for (int b = -5; b <= 5; ++b)
                REQUIRE(trace(p.mx + a * std::sqrt(p.vx), p.my + b * std::sqrt(p.vy)).first ==
                        expected[i]);
        const float* v = &values[4 * i];  // the means of steps and t, then their variances
        const auto [t, tVariance] =
            quadrature2([&](double x, double y) { return trace(x, y).second; }, p,
                        [](double, double, double) { return std::vector<double>{}; });
        INFO("at " << p.mx << ", " << p.my << ": " << v[0] << " steps, variance " << v[2]
                   << ", against " << expected[i] << "; t " << v[1] << " against " << t);
        CHECK(std::abs(v[0] - expected[i]) <= 1e-3);
        CHECK(v[2] <= 1e-3);
        // t's float rounding over 7 steps of terms near 1.
        CHECK(std::abs(v[1] - t) <= 1e-5 * t);
    }
}

TEST_CASE("one value read twice is one value", "[lavapipe]") {
    // b = sin(x) + 2 has a residual (sin is not affine), so the linear parts alone give the two
    // operands of min(b, b) and b / b a covariance short of their variances. Read twice by one
    // instruction, b gets a normal of its own (analysis/shared_residuals.hpp): min(b, b) is b by
    // quadrature (Clark's minimum of operands of correlation 1), max(b, b) - b is 0, and b / b =
    // b (1 / b) has the mean mu E[1/b] + Cov(b, 1/b), which the reciprocal's slope makes 1
    // (docs/correlation.md, "Shared residuals"), to float rounding. Before, min(b, b) was 1.99
    // against 2.31 at the first point and b / b 1.07.
    const auto b = [](double x, double) { return std::sin(x) + 2.0; };
    const std::vector<Point> points = {
        {1.0, 2.0, 2.0, 2.0}, {0.3, 0.7, 0.5, 0.5}, {4.0, 0.0, 0.1, 0.1}};
    const auto minimum = moments2("float b = sin(p.x) + 2.0; return min(b, b);", "blc", points);
    const auto excess = moments2("float b = sin(p.x) + 2.0; return max(b, b) - b;", "blc", points);
    const auto ratio = moments2("float b = sin(p.x) + 2.0; return b / b;", "blc", points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto exact =
            quadrature2(b, points[i], [](double, double, double) { return std::vector<double>{}; });
        INFO("point " << i << ": min " << minimum[i].first << ", " << minimum[i].second << " vs "
                      << exact.first << ", " << exact.second << "; max - b " << excess[i].first
                      << "; b / b " << ratio[i].first);
        checkClose(minimum[i], exact);
        CHECK(std::abs(excess[i].first) <= 1e-6);
        CHECK(excess[i].second <= 1e-6);
        CHECK(std::abs(ratio[i].first - 1.0) <= 1e-6);
    }
}

TEST_CASE("atan2 wraps at its cut and is uniform about the origin", "[lavapipe]") {
    // The angle of q = p - c about a mean at c with equal variances is uniform on (-pi, pi]:
    // mean 0 and variance pi^2 / 3 exactly.
    const std::string angle = "return atan(p.y - 0.7, p.x - 0.3);";
    const std::vector<Point> centred = {{0.3, 0.7, 1e-4, 1e-4}, {0.3, 0.7, 4.0, 4.0}};
    for (const auto& got : moments2(angle, "blc", centred))
        checkClose(got, {0.0, std::numbers::pi * std::numbers::pi / 3.0});
    // Means on and beside the cut at +-pi (q.x < 0, q.y near 0), where atan2 takes both ends,
    // and one off it, against 2-D quadrature split at the cut. The angle about the means'
    // direction is a normal by the Taylor form, wrapped: within 2% of pi on the mean and 5% on
    // the variance where the means are 10 standard deviations from the origin, 5% of pi and
    // 12.5% from 4 or with unequal variances (the Taylor form's error there). sin(6 atan2) is
    // continuous across the cut and reads the angle unwrapped (analysis/periodic_angles.hpp):
    // its mean within 0.02, where the wrapped law, taken for a normal, gave 0.
    // (-0.05 at the second point; the Taylor form's variance leaves 0.018 at the last.)
    struct Case {
        Point p;
        double tolerance;
    };
    const std::vector<Case> cases = {{{-0.7, 0.7, 0.01, 0.01}, 0.02},
                                     {{-0.7, 0.71, 0.01, 0.01}, 0.02},
                                     {{-0.7, 0.68, 0.01, 0.01}, 0.02},
                                     {{-0.1, 0.75, 0.01, 0.01}, 0.05},
                                     {{1.3, 1.2, 0.04, 0.01}, 0.05}};
    auto atan2Of = [](double x, double y) { return std::atan2(y - 0.7, x - 0.3); };
    auto cut = [](double x, double lo, double hi) {
        return x < 0.3 && lo < 0.7 && 0.7 < hi ? std::vector<double>{0.7} : std::vector<double>{};
    };
    std::vector<Point> points;
    for (const Case& c : cases) points.push_back(c.p);
    const auto got = moments2(angle, "blc", points);
    const auto waves = moments2("return sin(6.0 * atan(p.y - 0.7, p.x - 0.3));", "blc", points);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Point& p = cases[i].p;
        INFO("point " << p.mx << ", " << p.my << ", " << p.vx << ", " << p.vy);
        const auto [mean, variance] = quadrature2(atan2Of, p, cut);
        const auto wave =
            quadrature2([&](double x, double y) { return std::sin(6.0 * atan2Of(x, y)); }, p, cut);
        INFO("mean " << got[i].first << " vs " << mean << ", variance " << got[i].second << " vs "
                     << variance << "; sin(6 atan2) " << waves[i].first << " vs " << wave.first);
        CHECK(std::abs(got[i].first - mean) <= cases[i].tolerance * std::numbers::pi);
        CHECK(std::abs(got[i].second - variance) <= 2.5 * cases[i].tolerance * variance + 1e-6);
        CHECK(std::abs(waves[i].first - wave.first) <= 0.02);
    }
}

TEST_CASE("exp of a negative square is the Gaussian integral exactly", "[lavapipe]") {
    // exp(k y^2) for y affine in x and k <= 0, however written: against the closed form
    // E[e^(c Y^2)] = e^(c mu^2 / d) / sqrt(d), d = 1 - 2 c s^2, in double, to the relative 1e-5
    // (mean) and 1e-4 (variance) of float rounding through exp of arguments up to 40 in size,
    // and where the value underflows the floats, to 1e-37. Composed from the product's moments
    // and exp's rule, m = 18.3, v = 100 had a mean of 0.0020 for 0.0133.
    struct Case {
        const char* glsl;
        double k;      // exp(k y^2)
        double scale;  // y = scale x + shift
        double shift;
    };
    const Case cases[] = {
        {"return exp(-x * x);", -1.0, 1.0, 0.0},
        {"return exp(-2.0 * x * x);", -2.0, 1.0, 0.0},
        {"return exp(-(x * x) / 3.0);", -1.0 / 3.0, 1.0, 0.0},
        {"return exp(x * x * -0.5);", -0.5, 1.0, 0.0},
        {"float y = 0.5 * x - 1.0; return exp(-y * y);", -1.0, 0.5, -1.0},
    };
    auto gaussianIntegral = [](double c, double mu, double var) {
        const double d = 1.0 - 2.0 * c * var;
        return std::exp(c * mu * mu / d) / std::sqrt(d);
    };
    std::vector<std::pair<double, double>> points;
    for (const double m : {-2.7, -0.5, 0.0, 0.3, 1.0, 3.7, 18.3})
        for (const double v : {1e-6, 1e-2, 0.25, 1.0, 1e2})
            points.emplace_back(static_cast<float>(m), static_cast<float>(v));
    for (const Case& c : cases) {
        INFO(c.glsl);
        const auto got = moments(c.glsl, "blc", points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const double mu = c.scale * points[i].first + c.shift;
            const double var = c.scale * c.scale * points[i].second;
            const double mean = gaussianIntegral(c.k, mu, var);
            // E[f^2] / E[f]^2 - 1 by log1p and expm1: E[f^2] - E[f]^2 cancels in double too,
            // by 1e-3 at v = 1e-6.
            const double a = -2.0 * c.k * var;
            const double logRatio = std::log1p(a) - 0.5 * std::log1p(2.0 * a) +
                                    4.0 * c.k * c.k * mu * mu * var / ((1.0 + a) * (1.0 + 2.0 * a));
            const double variance = mean * mean * std::expm1(logRatio);
            INFO("m = " << points[i].first << ", v = " << points[i].second << ": " << got[i].first
                        << ", " << got[i].second << " vs " << mean << ", " << variance);
            CHECK(std::abs(got[i].first - mean) <= 1e-5 * mean + 1e-37);
            CHECK(std::abs(got[i].second - variance) <= 1e-4 * variance + 1e-37);
        }
    }
    // Its slope: the sum with x reads Cov(exp(-x^2), x) from the linear part.
    checkExactly(
        "return exp(-x * x) + 0.5 * x;", [](double x) { return std::exp(-x * x) + 0.5 * x; }, none,
        points);
}

TEST_CASE("each rule's slope agrees with quadrature", "[lavapipe]") {
    // E[X f(X)] = m E[f] + Cov(X, f(X)) and Var(f(X) + 2X) = Var f + 4 v + 4 Cov(X, f(X)): the
    // variant's product and sum read the linear part that f's slope gave. For the Gaussian
    // closed forms the slope is exact, so both are within the float rounding of checkExact's
    // bound; the functions below each stand for one runtime slope.
    struct Case {
        const char* f;  // GLSL of x
        std::function<double(double)> reference;
        Breaks breaks;
        double maxVariance;
        const char* prelude = "";  // statements before the return
    };
    const std::vector<Case> cases = {
        {"sin(x)", [](double x) { return std::sin(x); }, none, 1e2},
        {"cos(x)", [](double x) { return std::cos(x); }, none, 1e2},
        {"exp(x)", [](double x) { return std::exp(x); }, none, 2.0},
        {"exp2(x)", [](double x) { return std::exp2(x); }, none, 2.0},
        {"abs(x)", [](double x) { return std::abs(x); }, at({0.0}), 1e2},
        {"sign(x)", [](double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }, at({0.0}), 1e2},
        {"fract(x)", [](double x) { return x - std::floor(x); }, integers, 1e2},
        {"floor(x)", [](double x) { return std::floor(x); }, integers, 1e2},
        {"ceil(x)", [](double x) { return std::ceil(x); }, integers, 1e2},
        {"step(0.25, x)", [](double x) { return x < 0.25 ? 0.0 : 1.0; }, at({0.25}), 1e2},
        {"(x < 0.7 ? 2.0 : -1.0)", [](double x) { return x < 0.7 ? 2.0 : -1.0; }, at({0.7}), 1e2},
        {"(abs(x - 0.2) < 0.5 ? 2.0 : -1.0)",
         [](double x) { return std::abs(x - 0.2) < 0.5 ? 2.0 : -1.0; }, at({-0.3, 0.7}), 1e2},
        {"clamp(x, -0.5, 1.5)", [](double x) { return std::clamp(x, -0.5, 1.5); }, at({-0.5, 1.5}),
         1e2},
        {"smoothstep(-1.0, 2.0, x)",
         [](double x) {
             const double t = std::clamp((x + 1.0) / 3.0, 0.0, 1.0);
             return t * t * (3.0 - 2.0 * t);
         },
         at({-1.0, 2.0}), 1e2},
        {"max(x, 0.3)", [](double x) { return std::max(x, 0.3); }, at({0.3}), 1e2},
        {"min(x, 0.3)", [](double x) { return std::min(x, 0.3); }, at({0.3}), 1e2},
        {"step(0.5, fract(x))", [](double x) { return x - std::floor(x) >= 0.5 ? 1.0 : 0.0; },
         halves, 1e2},
        {"step(fract(x), 0.25)", [](double x) { return x - std::floor(x) <= 0.25 ? 1.0 : 0.0; },
         quarters, 1e2},
        {"step(sin(x), 0.0)", [](double x) { return std::sin(x) <= 0.0 ? 1.0 : 0.0; },
         multiplesOfPi, 1e2},
        {"step(0.3, cos(x))", [](double x) { return std::cos(x) >= 0.3 ? 1.0 : 0.0; },
         cosineCrossings, 1e2},
        {"d * d", [](double x) { return std::pow(2.0 * (x - std::floor(x)) - 0.5, 2); }, integers,
         1e2, "float d = fract(x) * 2.0 - 0.5;"},
        {"mod(x, 0.5)", [](double x) { return x - 0.5 * std::floor(x / 0.5); },
         [](double lo, double hi) {
             std::vector<double> halves = integers(2.0 * lo, 2.0 * hi);
             for (double& h : halves) h *= 0.5;
             return halves;
         },
         1e2},
    };
    const std::vector<double> means = {-2.7, -0.5, 0.0, 0.3, 1.0, 3.7};
    const std::vector<double> variances = {1e-6, 1e-2, 0.3, 1.0, 1e2};
    for (const Case& c : cases) {
        INFO(c.f);
        std::vector<std::pair<double, double>> points;
        for (const double m : means)
            for (const double v : variances)
                if (v <= c.maxVariance)
                    points.emplace_back(static_cast<float>(m), static_cast<float>(v));
        const std::string f = c.f;
        const std::string prelude = c.prelude;
        const auto product = moments(prelude + "return x * (" + f + ");", "blc", points);
        const auto sum = moments(prelude + "return " + f + " + 2.0 * x;", "blc", points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const auto [m, v] = points[i];
            INFO("m = " << m << ", v = " << v);
            const double s = std::sqrt(v);
            const auto [fm, fv] = quadrature(c.reference, m, s, c.breaks);
            const double xf =
                quadrature([&](double x) { return x * c.reference(x); }, m, s, c.breaks).first;
            const double sumVariance =
                quadrature([&](double x) { return c.reference(x) + 2.0 * x; }, m, s, c.breaks)
                    .second;
            INFO("E[x f] " << product[i].first << " vs " << xf << "; Var(f + 2x) " << sum[i].second
                           << " vs " << sumVariance);
            // As checkExact: the float rounding of terms the size of the second moments, here
            // of x f (its scale (|m| + s)(1 + |E f| + sd f)) and of f + 2x. Where v is small the
            // slope's share beta v is below that, and larger v tests it.
            const double fScale = 1.0 + std::abs(fm) + std::sqrt(fv);
            CHECK(std::abs(product[i].first - xf) <= 4e-5 * (std::abs(m) + s) * fScale);
            const double sumScale = fScale + 2.0 * (std::abs(m) + s);
            CHECK(std::abs(sum[i].second - sumVariance) <= 4e-5 * sumScale * sumScale);
        }
    }
}

TEST_CASE("approximate slopes are within their rules' tolerance", "[lavapipe]") {
    // sqrt, inversesqrt, log, pow and 1/x take the slope of the same box as their moments, atan
    // that of the same Taylor form, atan2 its gradient at the means (first order). Checked on
    // Cov(x, f) = E[x f(x)] - m E[f], for means at least 6 standard deviations from the pole: the
    // approximate rules' documented 1% of the mean's scale, and 5% of the covariance's own
    // scale s sd(f) for the slope.
    struct Case {
        const char* f;
        std::function<double(double)> reference;
    };
    const std::vector<Case> cases = {
        {"sqrt(x)", [](double x) { return std::sqrt(x); }},
        {"inversesqrt(x)", [](double x) { return 1.0 / std::sqrt(x); }},
        {"log(x)", [](double x) { return std::log(x); }},
        {"pow(x, 2.5)", [](double x) { return std::pow(x, 2.5); }},
        {"(1.0 / x)", [](double x) { return 1.0 / x; }},
        {"atan(x)", [](double x) { return std::atan(x); }},
        {"atan(x, 1.0)", [](double x) { return std::atan2(x, 1.0); }},
        {"atan(2.0, x)", [](double x) { return std::atan2(2.0, x); }},
    };
    std::vector<std::pair<double, double>> points;
    for (const double m : {0.5, 1.0, 3.0, 20.0})
        for (const double relative : {1e-3, 0.05, 1.0 / 6.0})
            points.emplace_back(static_cast<float>(m),
                                static_cast<float>((relative * m) * (relative * m)));
    for (const Case& c : cases) {
        INFO(c.f);
        const auto product = moments(std::string("return x * ") + c.f + ";", "blc", points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const auto [m, v] = points[i];
            const double s = std::sqrt(v);
            const double lowest = m - 5.9 * s;
            const auto [fm, fv] = quadrature(c.reference, m, s, none, lowest);
            const double xf =
                quadrature([&](double x) { return x * c.reference(x); }, m, s, none, lowest).first;
            // The slope's share of E[x f] is Cov(x, f) = beta v: the check is on it, within 1%
            // of the covariance's scale s sd(f) besides the mean's 1%.
            const double covariance = xf - m * fm;
            const double got = product[i].first - m * fm;
            INFO("m = " << m << ", v = " << v << ": Cov(x, f) " << got << " vs " << covariance);
            CHECK(std::abs(got - covariance) <=
                  0.05 * s * std::sqrt(fv) + 1e-2 * m * (std::abs(fm) + std::sqrt(fv)));
        }
    }
}

TEST_CASE("extreme inputs through correlated expressions stay finite", "[lavapipe]") {
    // Sums and products of a value with functions of itself carry the linear parts; at any mean
    // and variance the result is finite with a variance of at least 0.
    const std::vector<const char*> bodies = {
        "return x * (1.0 - x);",
        "return sin(x) + x;",
        "return x * fract(x);",
        "return max(x, 0.0) * x;",
        "return step(0.5, fract(x)) * step(0.5, fract(x * 0.5));",
        "return (x < 0.5 && x > -0.5) ? 1.0 : 0.0;",
        "return mix(x, 1.0 - x, clamp(x, 0.0, 1.0));",
        "return exp(-x * x);"};
    const std::vector<double> means = {-1e4, -1.0, 0.0, 1e-6, 0.5, 1.0, 1e4};
    const std::vector<double> variances = {0.0, 1e-30, 1e-12, 1.0, 1e4, 1e12};
    std::vector<std::pair<double, double>> points;
    for (const double m : means)
        for (const double v : variances) points.emplace_back(m, v);
    for (const char* body : bodies) {
        INFO(body);
        const auto got = moments(body, "blc", points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            INFO("m = " << points[i].first << ", v = " << points[i].second << ": " << got[i].first
                        << ", " << got[i].second);
            CHECK(std::isfinite(got[i].first));
            CHECK(std::isfinite(got[i].second));
            CHECK(got[i].second >= 0.0F);
        }
    }
}
