// Integers from varying values (docs/rules.md §1): comparisons and equality of an integer cell
// against the float comparisons half an integer apart, computed in double from the floor's exact
// moments; a parity tested by == against the float parity it is one minus; the law of a value on
// three integers from its mean and variance; a hash of one cell by the cell's law.
#include "lavapipe.hpp"
#include "quadrature.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using namespace blc;

// The band-limited (mean, variance) of `body` (of float shade(vec2 p)) at vec2 points of equal
// variances.
std::vector<std::pair<double, double>> at(const std::string& body,
                                          const std::vector<std::array<double, 3>>& points) {
    std::vector<test::Point2> inputs;
    for (const auto& [x, y, v] : points) inputs.push_back({x, y, v, v});
    return test::moments2(body, "blc", inputs);
}

}  // namespace

TEST_CASE("integer comparisons are the float comparisons half an integer apart", "[lavapipe]") {
    // k = int(floor(x)) + int(floor(y)) has the sum of the floors' moments (mf, vf); each
    // comparison with 3 is the normal probability of k - 3 beyond the half-integer that no
    // integer crosses (k < 3: k - 3 < -1/2), and k == 3 the mass between -1/2 and 1/2. The
    // reference takes mf and vf from quadrature in double; the rule's float moments and erf
    // approximation are within 1e-5 of P. (Two cells: a comparison of one cell alone takes the
    // cell's law instead, tested below.)
    struct Case {
        const char* condition;
        double lo, hi;  // the event lo < k - 3 < hi
    };
    const double inf = INFINITY;
    const std::vector<Case> cases = {{"k < 3", -inf, -0.5}, {"k <= 3", -inf, 0.5},
                                     {"k > 3", 0.5, inf},   {"k >= 3", -0.5, inf},
                                     {"k == 3", -0.5, 0.5}, {"k != 3", -0.5, 0.5}};
    std::vector<std::array<double, 3>> points;
    for (const double m : {2.2, 3.5, 4.9, -1.3})
        for (const double v : {0.04, 0.25, 1.0, 4.0}) points.push_back({m, 0.5, v});
    for (const Case& c : cases) {
        INFO(c.condition);
        const auto got = at(std::string("int k = int(floor(p.x)) + int(floor(p.y)); return (") +
                                c.condition + ") ? 1.0 : 0.0;",
                            points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const auto [m, my, v] = points[i];
            auto floorMoments = [&](double mean) {
                return test::quadrature([](double x) { return std::floor(x); }, mean, std::sqrt(v),
                                        test::integers);
            };
            const auto [mx, vx] = floorMoments(m);
            const auto [myf, vy] = floorMoments(my);
            const double mf = mx + myf;
            const double vf = vx + vy;
            const double s = std::sqrt(vf);
            const double inside =
                test::normalCdf((c.hi - (mf - 3.0)) / s) - test::normalCdf((c.lo - (mf - 3.0)) / s);
            const double expected = std::string(c.condition) == "k != 3" ? 1.0 - inside : inside;
            INFO("m = " << m << ", v = " << v << ": " << got[i].first << " vs " << expected);
            CHECK(std::abs(got[i].first - expected) <= 1e-5);
        }
    }
}

TEST_CASE("an integer parity tested by == is one minus the float parity", "[lavapipe]") {
    // (i + j) % 2 lies on {0, 1}: its law is fixed by its mean, and parity == 0 has probability
    // 1 - E[parity]. E[parity] is the float rule's mod(floor(x) + floor(y), 2.0) (checked against
    // the discretized normal in clamped_domain_test.cpp); the same values in float: 1e-6.
    std::vector<std::array<double, 3>> points;
    for (int i = 0; i < 12; ++i)
        points.push_back({-5.0 + 10.0 * std::fmod(i * 0.618, 1.0),
                          -5.0 + 10.0 * std::fmod(i * 0.755 + 0.3, 1.0), 0.01 * (1 + i * i)});
    const auto parity = at("return mod(floor(p.x) + floor(p.y), 2.0);", points);
    // Two scalar cells, whose sum the integer rules carry (floor(p), one vec2 cell, would take
    // the cell's law).
    const auto even =
        at("int parity = (int(floor(p.x)) + int(floor(p.y))) % 2; return parity == 0 ? 1.0 : 0.0;",
           points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        INFO("point " << i << ": " << even[i].first << " vs 1 - " << parity[i].first);
        CHECK(std::abs(even[i].first - (1.0 - parity[i].first)) <= 1e-6);
    }
}

TEST_CASE("a value on three integers has its law from its mean and variance", "[lavapipe]") {
    // a = int(clamp(floor(x), 0.0, 2.0)) lies on {0, 1, 2}: with a's mean m and variance v (from
    // float(a), the same variant's rules), P(a = 2) = (v + m^2 - m) / 2 and P(a = 1) =
    // m - 2 P(a = 2). Both variants compute the same values in float: 1e-5.
    const std::string cell = "int a = int(clamp(floor(p.x), 0.0, 2.0)); ";
    std::vector<std::array<double, 3>> points;
    for (const double m : {0.2, 1.1, 1.9, 2.6})
        for (const double v : {0.04, 0.3, 1.0}) points.push_back({m, 0.0, v});
    const auto moments = at(cell + "return float(a);", points);
    const auto one = at(cell + "return a == 1 ? 1.0 : 0.0;", points);
    const auto two = at(cell + "return a >= 2 ? 1.0 : 0.0;", points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto [m, v] = moments[i];
        const double p2 = std::clamp((v + m * m - m) / 2.0, 0.0, 1.0);
        const double p1 = std::clamp(m - 2.0 * p2, 0.0, 1.0);
        INFO("point " << i << " (a: " << m << ", " << v << "): P(a = 1) " << one[i].first << " vs "
                      << p1 << ", P(a = 2) " << two[i].first << " vs " << p2);
        CHECK(std::abs(one[i].first - p1) <= 1e-5);
        CHECK(std::abs(two[i].first - p2) <= 1e-5);
    }
}

TEST_CASE("a hash of an integer cell takes the cell's law", "[lavapipe]") {
    // h(k) = fract(sin(k * 12.9898) * 43758.5453) of k = floor(x): E[h] = sum over k of
    // P(floor X = k) h(k), from the normal CDF in double and h(k) as the shader computes it (at
    // x = k + 0.5 with zero variance, which is the original shader's value, zero_variance tests).
    // On three integers the cell's law is exact: within 1e-5 (the floor's moments, the float
    // sums). A mass q beyond them (at k - 2, say) is moved onto them by matching the moments:
    // k - 1 gains 3q, k loses 3q, k + 1 gains q, so E[h] moves by at most 4q (h in [0, 1]).
    // Gaussian rules gave h a uniform law (mean 1/2, variance 1/12) up to 8 sigma inside the
    // cell. The same for an integer hash by bit operations, which have no rule of their own.
    const std::string hash =
        GENERATE(std::string("return fract(sin(floor(p.x) * 12.9898) * 43758.5453);"),
                 std::string("int c = int(floor(p.x)); int h = (c * 7919) ^ (c >> 2); "
                             "return float(h & 255) / 255.0;"));
    INFO(hash);
    std::vector<std::array<double, 3>> points;
    for (const double m : {0.5, 0.9, 1.02, 3.3, -2.7, 7.95})
        for (const double v : {1e-6, 0.004, 0.0225, 0.0625}) points.push_back({m, 0.0, v});
    std::vector<std::array<double, 3>> integers;
    for (int k = -8; k <= 12; ++k) integers.push_back({k + 0.5, 0.0, 0.0});
    const auto h = at(hash, integers);
    const auto got = at(hash, points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto [m, unused, v] = points[i];
        double mean = 0.0;
        double second = 0.0;
        double cell = 0.0;  // the floor's mean
        std::vector<double> p;
        for (int k = -8; k <= 12; ++k) {
            const double s = std::sqrt(v);
            p.push_back(test::normalCdf((k + 1 - m) / s) - test::normalCdf((k - m) / s));
            const double value = h[static_cast<std::size_t>(k + 8)].first;
            mean += p.back() * value;
            second += p.back() * value * value;
            cell += p.back() * k;
        }
        const int k = static_cast<int>(std::nearbyint(cell));
        double beyond = 1.0;
        for (int j = k - 1; j <= k + 1; ++j) beyond -= p.at(static_cast<std::size_t>(j + 8));
        const double tolerance = 1e-5 + 4.0 * std::max(beyond, 0.0);
        INFO("m = " << m << ", v = " << v << ": " << got[i].first << ", " << got[i].second << " vs "
                    << mean << ", " << second - mean * mean << " (within " << tolerance << ")");
        CHECK(std::abs(got[i].first - mean) <= tolerance);
        CHECK(std::abs(got[i].second - (second - mean * mean)) <= tolerance);
    }
}
