// The gh:K rule set (docs/rules.md, "Quadrature along the input") on lavapipe: on one input it
// is K-point Gauss-Hermite quadrature of the code up to where the set's lines end; on two, the
// same along the direction the operands vary in, exact for a function of one affine form of the
// input; its slope carries the covariance with the input to the code after it; and on a
// highlight of a wave, whose law is far from any Gaussian, it is near the truth where blc's
// moment rules are not.
#include "lavapipe.hpp"
#include "numeric/gauss_hermite.hpp"
#include "quadrature.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

namespace {

using namespace blc;
using namespace blc::test;

// E[f(X)] and Var f(X) for X ~ N(m, v) by K-point Gauss-Hermite quadrature in double.
std::pair<double, double> gaussHermite(const std::function<double(double)>& f, double m, double v,
                                       unsigned count) {
    double mean = 0.0;
    double second = 0.0;
    for (const auto& node : numeric::gaussHermite(count)) {
        const double y = f(m + std::sqrt(v) * node.point);
        mean += node.weight * y;
        second += node.weight * y * y;
    }
    return {mean, second - mean * mean};
}

}  // namespace

TEST_CASE("gh:K on one input is K-point Gauss-Hermite quadrature", "[lavapipe]") {
    // The product is where the set's code ends (its result is stored): the quadrature of the
    // whole expression, the sin and the exp within it evaluated again at each node. Against the
    // same sums in double, within float rounding of the values (1e-5 of the scale). For 16
    // nodes and a variance up to 0.3 quadrature is the reference as well: there they integrate
    // f and f^2 to below that (at v = 1 the variance misses by up to 6e-3: the Gaussian factor
    // of f^2 is not a polynomial of low degree).
    const auto f = [](double x) { return std::sin(2.0 * x) * std::exp(-0.3 * x * x); };
    std::vector<std::pair<double, double>> points;
    for (const double m : {-1.3, 0.0, 0.4, 2.0})
        for (const double v : {1e-4, 0.01, 0.3, 1.0}) points.emplace_back(m, v);
    for (const unsigned count : {4U, 16U}) {
        const std::string rules = "gh:" + std::to_string(count);
        INFO(rules);
        const auto got = moments("return sin(2.0 * x) * exp(-0.3 * x * x);", rules.c_str(), points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const auto [m, v] = points[i];
            const auto [mean, variance] = gaussHermite(f, m, v, count);
            INFO("m = " << m << ", v = " << v << ": " << got[i].first << ", " << got[i].second
                        << " vs " << mean << ", " << variance);
            CHECK(std::abs(got[i].first - mean) <= 1e-5);
            CHECK(std::abs(got[i].second - variance) <= 1e-5);
            if (count == 16 && v <= 0.3) {
                const auto [qm, qv] = quadrature(f, m, std::sqrt(v), none);
                CHECK(std::abs(got[i].first - qm) <= 1e-5);
                CHECK(std::abs(got[i].second - qv) <= 1e-5);
            }
        }
    }
}

TEST_CASE("gh:K on two inputs integrates along the direction they vary in", "[lavapipe]") {
    // exp(sin(u)) + 0.1 u of u = 0.8 x - 1.7 y, the inputs of unequal variances: every operand
    // varies along (0.8 sx, -1.7 sy) in standard deviations, so the one direction is the whole
    // integral, 1-D quadrature in u ~ N(0.8 mx - 1.7 my, 0.64 vx + 2.89 vy). 24 nodes for u's
    // standard deviation of up to 1.1.
    const std::vector<Point2> points = {{0.3, 0.7, 0.05, 0.02},
                                        {-1.2, 2.5, 0.3, 0.3},
                                        {4.0, -0.5, 2e-3, 0.3},
                                        {0.0, 0.0, 1.0, 0.1}};
    const auto got =
        moments2("float u = 0.8 * p.x - 1.7 * p.y; return exp(sin(u)) + 0.1 * u;", "gh:24", points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Point2& p = points[i];
        const double mu = 0.8 * p.mx - 1.7 * p.my;
        const double su = std::sqrt(0.64 * p.vx + 2.89 * p.vy);
        const auto [mean, variance] =
            quadrature([](double u) { return std::exp(std::sin(u)) + 0.1 * u; }, mu, su, none);
        INFO("point " << p.mx << ", " << p.my << ", " << p.vx << ", " << p.vy << ": "
                      << got[i].first << ", " << got[i].second << " vs " << mean << ", "
                      << variance);
        CHECK(std::abs(got[i].first - mean) <= 1e-5 * (std::abs(mean) + std::sqrt(variance)));
        CHECK(std::abs(got[i].second - variance) <= 1e-4 * variance + 1e-7);
    }
}

TEST_CASE("a line under gh:K gives the code after it its covariance with the input", "[lavapipe]") {
    // Line 3 alone under gh:16; line 4, under blc, reads f's linear part: Var(f + 2u) =
    // Var f + 4 Var u + 4 Cov(f, u), exact when the quadrature's slope E[f t] is.
    CompileOptions options = bandlimited("blc");
    options.ruleAt = {{"test.glsl", 3, *ruleSetFromName("gh:16")}};
    const CompileResult kernel = compileSourceOrFail(
        "float shade(vec2 p) {\n"
        "    float u = 0.8 * p.x - 1.7 * p.y;\n"
        "    float f = exp(sin(u));\n"
        "    return f + 2.0 * u;\n"
        "}\n",
        options);
    const std::vector<Point2> points = {{0.3, 0.7, 0.05, 0.02}, {0.0, 0.0, 0.3, 0.1}};
    std::vector<float> inputs;
    for (const Point2& p : points)
        for (const double x : {p.mx, p.my, p.vx, p.vy}) inputs.push_back(static_cast<float>(x));
    const std::vector<float> values = evaluateOrFail(kernel, inputs);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Point2& p = points[i];
        const double mu = 0.8 * p.mx - 1.7 * p.my;
        const double su = std::sqrt(0.64 * p.vx + 2.89 * p.vy);
        const auto [mean, variance] =
            quadrature([](double u) { return std::exp(std::sin(u)) + 2.0 * u; }, mu, su, none);
        INFO("point " << i << ": " << values[2 * i] << ", " << values[2 * i + 1] << " vs " << mean
                      << ", " << variance);
        CHECK(std::abs(values[2 * i] - mean) <= 1e-5 * (std::abs(mean) + std::sqrt(variance)));
        CHECK(std::abs(values[2 * i + 1] - variance) <= 1e-4 * variance);
    }
}

TEST_CASE("gh:K follows a highlight whose law no Gaussian has", "[lavapipe]") {
    // pow(max(cos(u), 0), 25) of u = 3 x: the highlight is a narrow peak at each multiple of
    // 2 pi, so cos(u)'s law piles up at 1 and -1 and the mean is decided by the time u spends
    // near the peaks. blc takes cos(u) as a Gaussian of its moments and misses by a tenth and
    // more; 32 nodes along the input are within 1e-3 of quadrature at these spreads (u's
    // standard deviation up to 0.52, where the nodes near the middle are 0.29 apart in u and a
    // peak is 0.47 wide at half height: at twice the spread they miss it, docs/rules.md). The
    // variance's integrand, the square, has narrower peaks: within 1e-2.
    const auto f = [](double x) { return std::pow(std::max(std::cos(3.0 * x), 0.0), 25.0); };
    const auto breaks = [](double lo, double hi) {
        std::vector<double> b;  // where cos(3x) = 0
        for (double k = std::ceil((3.0 * lo - M_PI / 2) / M_PI); (k * M_PI + M_PI / 2) / 3.0 < hi;
             ++k)
            b.push_back((k * M_PI + M_PI / 2) / 3.0);
        return b;
    };
    std::vector<std::pair<double, double>> points;
    for (const double m : {0.0, 0.1, 0.5, 2.1})
        for (const double v : {0.002, 0.01, 0.03}) points.emplace_back(m, v);
    const std::string body = "return pow(max(cos(3.0 * x), 0.0), 25.0);";
    const auto quadrature32 = moments(body, "gh:32", points);
    const auto blc = moments(body, "blc", points);
    double blcWorst = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto [m, v] = points[i];
        const auto [mean, variance] = quadrature(f, m, std::sqrt(v), breaks);
        INFO("m = " << m << ", v = " << v << ": gh:32 " << quadrature32[i].first << ", blc "
                    << blc[i].first << " vs " << mean);
        CHECK(std::abs(quadrature32[i].first - mean) <= 1e-3);
        CHECK(std::abs(quadrature32[i].second - variance) <= 1e-2);
        blcWorst = std::max(blcWorst, std::abs(blc[i].first - mean));
    }
    INFO("blc's largest miss " << blcWorst);
    CHECK(blcWorst > 0.02);
}
