// Selects on a varying condition, sunk into their arms (docs/rules.md, "Selects sunk into their
// arms"): what follows a select is band-limited on each arm and weighed by the condition's
// probability. With the condition on p.y and the arms on p.x, which are independent, that
// mixture is the exact law, so the references below are the two arms' own, in double.
#include "lavapipe.hpp"
#include "quadrature.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using namespace blc;

// P(Y < 0) for Y ~ N(my, vy).
double below(double my, double vy) { return test::normalCdf(-my / std::sqrt(vy)); }

}  // namespace

TEST_CASE("a hash of one of two cells weighs each cell's law", "[lavapipe]") {
    // k is floor(x) where y < 0 and floor(x + 0.5) + 100 elsewhere, two components of one vec4
    // cell picked through a vector that is partly the cell's: h(k) = fract(sin(12.9898 k) *
    // 43758.5453) has E = P(y < 0) E[h(floor X)] + P(y >= 0) E[h(floor(X + 0.5) + 100)], each a
    // sum over the cells from the normal CDF. On three integers per arm each cell's law is
    // exact: within 1e-5 (the float sums), plus 4 q for a mass q beyond them (as for one cell,
    // integer_test.cpp). Taken as a Gaussian through the select, h came out uniform: mean 1/2
    // far inside every cell.
    const std::string body =
        "vec4 c = floor(vec4(p.x, p.x + 0.5, 0.25 * p.x, 3.0 * p.x));"
        "vec2 pick = p.y < 0.0 ? vec2(p.x, c.x) : vec2(p.y, c.y + 100.0);"
        "return fract(sin(pick.y * 12.9898) * 43758.5453);";
    // h as the shader computes it: arm a at x = k + 0.5, arm b at x = k, both at zero variance.
    constexpr int lo = -6;
    constexpr int hi = 10;
    std::vector<test::Point2> corners;
    for (int k = lo; k <= hi; ++k) corners.push_back({k + 0.5, -1.0, 0.0, 0.0});
    for (int k = lo; k <= hi; ++k) corners.push_back({static_cast<double>(k), 1.0, 0.0, 0.0});
    const auto h = test::moments2(body, "blc", corners);
    std::vector<test::Point2> points;
    for (const double mx : {0.5, 1.02, 3.3, -2.7})
        for (const double v : {1e-6, 0.004, 0.0625})
            for (const double my : {-2.0, 0.0, 0.3}) points.push_back({mx, my, v, v});
    const auto got = test::moments2(body, "blc", points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto [mx, my, v, vy] = points[i];
        const double s = std::sqrt(v);
        // An arm's first and second moments, and its mass beyond three integers.
        auto arm = [&](double offset, std::size_t first) {
            double mean = 0.0, second = 0.0, cell = 0.0;
            std::vector<double> p;
            for (int k = lo; k <= hi; ++k) {
                p.push_back(test::normalCdf((k + 1 - mx - offset) / s) -
                            test::normalCdf((k - mx - offset) / s));
                const double value = h.at(first + static_cast<std::size_t>(k - lo)).first;
                mean += p.back() * value;
                second += p.back() * value * value;
                cell += p.back() * k;
            }
            const int k = static_cast<int>(std::nearbyint(cell));
            double beyond = 1.0;
            for (int j = k - 1; j <= k + 1; ++j) beyond -= p.at(static_cast<std::size_t>(j - lo));
            return std::array<double, 3>{mean, second, std::max(beyond, 0.0)};
        };
        const auto a = arm(0.0, 0);
        const auto b = arm(0.5, static_cast<std::size_t>(hi - lo + 1));
        const double pa = below(my, vy);
        const double mean = pa * a[0] + (1.0 - pa) * b[0];
        const double var = pa * a[1] + (1.0 - pa) * b[1] - mean * mean;
        const double tolerance = 1e-5 + 4.0 * (a[2] + b[2]);
        INFO("(" << mx << ", " << my << "), v = " << v << ": " << got[i].first << ", "
                 << got[i].second << " vs " << mean << ", " << var << " (within " << tolerance
                 << ")");
        CHECK(std::abs(got[i].first - mean) <= tolerance);
        CHECK(std::abs(got[i].second - var) <= tolerance);
    }
}

TEST_CASE("an edge of one of two shapes is each shape's edge, weighed", "[lavapipe]") {
    // smoothstep(0, 0.5, d) of d = x where y < 0 and 3 - x elsewhere: E = P(y < 0) E[s(X)] +
    // P(y >= 0) E[s(3 - X)], each arm by smoothstep's own rule on x alone (exact on a Gaussian,
    // bandlimit_test.cpp) and by quadrature in double. Against the arms alone: 1e-6, the float
    // arithmetic of the mixture. Against quadrature: 1e-5 (the variance's was 2e-4 until
    // smoothstep's moments far past an end were taken about that end, bandlimit_test.cpp).
    // Through the select's mixture, one Gaussian of two modes, the edge was wrong by up to 0.2 at
    // y's mean 0.
    const std::string body =
        "float d = p.y < 0.0 ? p.x : 3.0 - p.x; return smoothstep(0.0, 0.5, d);";
    auto step = [](double d) {
        const double t = std::clamp(d / 0.5, 0.0, 1.0);
        return t * t * (3.0 - 2.0 * t);
    };
    std::vector<test::Point2> points;
    for (const double mx : {0.1, 0.4, 1.5, 2.8})
        for (const double v : {0.01, 0.1, 1.0})
            for (const double my : {-1.0, 0.0, 0.2}) points.push_back({mx, my, v, v});
    const auto got = test::moments2(body, "blc", points);
    const auto a = test::moments2("return smoothstep(0.0, 0.5, p.x);", "blc", points);
    const auto b = test::moments2("return smoothstep(0.0, 0.5, 3.0 - p.x);", "blc", points);
    // The mixture of two arms' (mean, variance) with the first's probability p.
    auto mixture = [](double p, std::pair<double, double> a, std::pair<double, double> b) {
        const double mean = p * a.first + (1.0 - p) * b.first;
        const double second =
            p * (a.second + a.first * a.first) + (1.0 - p) * (b.second + b.first * b.first);
        return std::make_pair(mean, second - mean * mean);
    };
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto [mx, my, v, vy] = points[i];
        const double s = std::sqrt(v);
        const double pa = below(my, vy);
        const auto alone = mixture(pa, a[i], b[i]);
        const auto exact = mixture(
            pa, test::quadrature(step, mx, s, test::at({0.0, 0.5})),
            test::quadrature([&](double x) { return step(3.0 - x); }, mx, s, test::at({2.5, 3.0})));
        INFO("(" << mx << ", " << my << "), v = " << v << ": " << got[i].first << ", "
                 << got[i].second << " vs the arms alone " << alone.first << ", " << alone.second
                 << " and quadrature " << exact.first << ", " << exact.second);
        CHECK(std::abs(got[i].first - alone.first) <= 1e-6);
        CHECK(std::abs(got[i].second - alone.second) <= 1e-6);
        CHECK(std::abs(got[i].first - exact.first) <= 1e-5);
        CHECK(std::abs(got[i].second - exact.second) <= 1e-5);
    }
}
