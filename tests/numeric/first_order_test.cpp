// The first-order set ("blc:linear", src/rules/first_order_rules.cpp) against the delta method
// computed independently: the gradient of the whole expression by central differences in double
// precision, Var = sum_i (df/dx_i)^2 v_i for independent input components, or J Sigma J^T
// through the Jacobian of normalize where a product's variance enters as a residual.
#include "lavapipe.hpp"
#include "quadrature.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <functional>

namespace {

using namespace blc;
using namespace blc::test;

using Point = Point2;

// The central difference's truncation, h^2 f''' / 6 with h = 1e-5, is far below float rounding.
double partial(const std::function<double(double, double)>& f, double x, double y, int axis) {
    const double h = 1e-5;
    return axis == 0 ? (f(x + h, y) - f(x - h, y)) / (2 * h)
                     : (f(x, y + h) - f(x, y - h)) / (2 * h);
}

// Float rounding of a few operations: 1e-5 of the mean's scale, 1e-4 of the variance; the
// difference quotient of f in double adds about 1e-10 / h = 1e-5 relative to the slope.
void checkClose(const std::pair<double, double>& got, double mean, double variance) {
    INFO("mean " << got.first << " vs " << mean << ", variance " << got.second << " vs "
                 << variance);
    CHECK(std::abs(got.first - mean) <= 1e-5 * (std::abs(mean) + std::sqrt(variance)) + 1e-6);
    CHECK(std::abs(got.second - variance) <= 2e-4 * variance + 1e-9);
}

}  // namespace

TEST_CASE("first order: compositions of smooth functions give the delta method's moments",
          "[lavapipe]") {
    struct Case {
        const char* body;
        std::function<double(double, double)> f;
    };
    const std::vector<Case> cases = {
        {"return sin(3.0 * p.x + p.y);", [](double x, double y) { return std::sin(3 * x + y); }},
        {"return cos(sqrt(p.x + 2.0 * p.y));",
         [](double x, double y) { return std::cos(std::sqrt(x + 2 * y)); }},
        {"return exp(-p.x) + log(p.y);",
         [](double x, double y) { return std::exp(-x) + std::log(y); }},
        {"return exp2(p.x) * 0.5 + log2(p.y);",
         [](double x, double y) { return std::exp2(x) * 0.5 + std::log2(y); }},
        {"return pow(p.x, 3.5) + inversesqrt(p.y);",
         [](double x, double y) { return std::pow(x, 3.5) + 1 / std::sqrt(y); }},
        {"return atan(p.x - p.y);", [](double x, double y) { return std::atan(x - y); }},
        {"return p.x / (p.y + 0.5 * p.x);", [](double x, double y) { return x / (y + 0.5 * x); }},
        {"return length(vec2(p.x + p.y, p.x - 2.0 * p.y));",
         [](double x, double y) { return std::hypot(x + y, x - 2 * y); }},
        {"return normalize(vec3(p, 1.0)).x + 2.0 * normalize(vec3(p, 1.0)).y;",
         [](double x, double y) {
             const double l = std::sqrt(x * x + y * y + 1);
             return x / l + 2 * y / l;
         }},
    };
    const std::vector<Point> points = {
        {0.7, 1.3, 0.01, 0.02}, {2.0, 0.4, 0.3, 1e-3}, {1.1, 3.0, 0.0, 0.5}, {0.3, 0.9, 0.0, 0.0}};
    for (const Case& c : cases) {
        INFO(c.body);
        const auto got = moments2(c.body, "blc:linear", points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const Point& p = points[i];
            const double dx = partial(c.f, p.mx, p.my, 0);
            const double dy = partial(c.f, p.mx, p.my, 1);
            checkClose(got[i], c.f(p.mx, p.my), dx * dx * p.vx + dy * dy * p.vy);
        }
    }
}

TEST_CASE("first order: normalize carries a product's residual variance through its Jacobian",
          "[lavapipe]") {
    // w = (x*x, y, 1): blc's exact square gives E[x^2] = m^2 + v and Var = 4 m^2 v + 2 v^2, of
    // which (2 m)^2 v is in the linear part and 2 v^2 is residual; y's variance is all linear.
    const std::vector<Point> points = {{0.8, -0.4, 0.2, 0.1}, {-1.5, 2.0, 0.5, 0.3}};
    for (int component = 0; component < 3; ++component) {
        const std::string body =
            "return normalize(vec3(p.x * p.x, p.y, 1.0))[" + std::to_string(component) + "];";
        INFO(body);
        const auto got = moments2(body, "blc:linear", points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const Point& p = points[i];
            const std::array<double, 3> w = {p.mx * p.mx + p.vx, p.my, 1.0};
            const std::array<double, 3> sigma = {4 * p.mx * p.mx * p.vx + 2 * p.vx * p.vx, p.vy,
                                                 0.0};
            auto n = [&](std::array<double, 3> v) {
                return v[component] / std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
            };
            double variance = 0.0;
            for (int j = 0; j < 3; ++j) {
                std::array<double, 3> up = w;
                std::array<double, 3> down = w;
                up[j] += 1e-5;
                down[j] -= 1e-5;
                const double jacobian = (n(up) - n(down)) / 2e-5;
                variance += jacobian * jacobian * sigma[j];
            }
            checkClose(got[i], n(w), variance);
        }
    }
}
