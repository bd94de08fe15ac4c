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

namespace {

// The mass of N(m, v) outside the three pieces [b - 1, b + 2) around the integer b <= m.
double beyondPieces(double m, double v) {
    const double b = std::floor(m);
    const double s = std::sqrt(v);
    return test::normalCdf((b - 1.0 - m) / s) + test::normalCdf((m - b - 2.0) / s);
}

// The hash of cell k, as the tests below write it.
const std::string kHash1 = "fract(sin(k * 12.9898) * 43758.5453)";

}  // namespace

TEST_CASE("a value of a cell and its fraction is integrated piece by piece", "[lavapipe]") {
    // mix(h(k), h(k + 1), w(f)) of k = floor(x), f = fract(x): linear in w on each piece, so that
    // two Gauss nodes per piece give E exactly for w of degree 3 (the cubic ramp), and also E[y^2]
    // for w linear (degree 2). The pieces are the three nearest the mean, renormalised: a mass q
    // beyond them moves the mean by at most 2q (y in [0, 1]) and the variance by at most 6q;
    // 1e-5 for the float sums and the erf approximation. Gaussian rules took h(k) and f as
    // independent, a mixture of the neighbouring cells' hashes at every cell edge.
    const bool cubic = GENERATE(false, true);
    const std::string w = cubic ? "f * f * (3.0 - 2.0 * f)" : "f";
    INFO(w);
    const std::string body = "float k = floor(p.x); float f = fract(p.x); float a = " + kHash1 +
                             "; k += 1.0; float b = " + kHash1 + "; return mix(a, b, " + w + ");";
    // h(k) as the shader computes it: at x = k with zero variance, where fract is 0.
    std::vector<std::array<double, 3>> integers;
    for (int k = -12; k <= 16; ++k) integers.push_back({static_cast<double>(k), 0.0, 0.0});
    const auto h = at(body, integers);
    auto hash = [&](int k) { return h.at(static_cast<std::size_t>(k + 12)).first; };
    auto y = [&](double x) {
        const double k = std::floor(x);
        const double t = x - k;
        const double u = cubic ? t * t * (3.0 - 2.0 * t) : t;
        return hash(static_cast<int>(k)) * (1.0 - u) + hash(static_cast<int>(k) + 1) * u;
    };
    std::vector<std::array<double, 3>> points;
    for (const double m : {0.5, 0.9, 1.02, 3.3, -2.7, 7.95})
        for (const double v : {1e-6, 0.004, 0.0225, 0.0625, 0.2}) points.push_back({m, 0.0, v});
    const auto got = at(body, points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto [m, unused, v] = points[i];
        const auto [mean, var] = test::quadrature(y, m, std::sqrt(v), test::integers);
        const double q = beyondPieces(m, v);
        INFO("m = " << m << ", v = " << v << ": " << got[i].first << ", " << got[i].second << " vs "
                    << mean << ", " << var << " (beyond the pieces " << q << ")");
        CHECK(std::abs(got[i].first - mean) <= 1e-5 + 2.0 * q);
        if (!cubic) CHECK(std::abs(got[i].second - var) <= 1e-5 + 6.0 * q);
    }
}

TEST_CASE("2-D value noise is integrated over the pieces of both components", "[lavapipe]") {
    // Bilinear value noise on the lattice, its weights the cubic ramps of fract(p): on each cell a
    // sum of corner hashes times products of a ramp in x and one in y, so that E is the sum over
    // cells and corners of h(corner) A(kx, dx) B(ky, dy), A and B 1-D integrals (in double) of a
    // ramp over one integer's interval. The tensor product of the two-node rules is exact for
    // degree 3 per component: E within 1e-5 + 2 (qx + qy), the masses beyond the pieces.
    const std::string hash = "fract(sin(dot(c, vec2(127.1, 311.7))) * 43758.5453)";
    const std::string body =
        "vec2 i = floor(p); vec2 f = fract(p); vec2 u = f * f * (3.0 - 2.0 * f); vec2 c = i; "
        "float a = " +
        hash + "; c = i + vec2(1.0, 0.0); float b = " + hash +
        "; c = i + vec2(0.0, 1.0); float d = " + hash +
        "; c = i + vec2(1.0, 1.0); float e = " + hash +
        "; return mix(mix(a, b, u.x), mix(d, e, u.x), u.y);";
    constexpr int lo = -4;
    constexpr int hi = 6;
    std::vector<std::array<double, 3>> corners;
    for (int ky = lo; ky <= hi; ++ky)
        for (int kx = lo; kx <= hi; ++kx)
            corners.push_back({static_cast<double>(kx), static_cast<double>(ky), 0.0});
    const auto h = at(body, corners);
    auto hash2 = [&](int kx, int ky) {
        return h.at(static_cast<std::size_t>((ky - lo) * (hi - lo + 1) + (kx - lo))).first;
    };
    // E[ramp_d(fract X) [floor X = k]], ramp_0 = 1 - u and ramp_1 = u.
    auto weight = [](int k, int d, double m, double s) {
        return test::quadrature(
                   [&](double x) {
                       if (std::floor(x) != k) return 0.0;
                       const double t = x - k;
                       const double u = t * t * (3.0 - 2.0 * t);
                       return d == 0 ? 1.0 - u : u;
                   },
                   m, s, test::integers)
            .first;
    };
    std::vector<test::Point2> points;
    for (const auto& [mx, my] : std::vector<std::pair<double, double>>{
             {0.5, 0.5}, {0.97, 2.1}, {-1.02, 3.6}, {2.5, -1.99}})
        for (const double v : {1e-6, 0.0225, 0.0625, 0.2}) points.push_back({mx, my, v, v * 0.5});
    const auto got = test::moments2(body, "blc", points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const test::Point2& p = points[i];
        double mean = 0.0;
        for (int ky = lo; ky < hi; ++ky)
            for (int kx = lo; kx < hi; ++kx)
                for (int dy = 0; dy <= 1; ++dy)
                    for (int dx = 0; dx <= 1; ++dx)
                        mean += hash2(kx + dx, ky + dy) * weight(kx, dx, p.mx, std::sqrt(p.vx)) *
                                weight(ky, dy, p.my, std::sqrt(p.vy));
        const double q = beyondPieces(p.mx, p.vx) + beyondPieces(p.my, p.vy);
        INFO("(" << p.mx << ", " << p.my << "), v = (" << p.vx << ", " << p.vy
                 << "): " << got[i].first << " vs " << mean << " (beyond the pieces " << q << ")");
        CHECK(std::abs(got[i].first - mean) <= 1e-5 + 2.0 * q);
    }
}
