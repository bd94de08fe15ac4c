// Double-precision references for the band-limiting tests: expectations of a function of a
// Gaussian (or of Yang & Barnes' tent, or a box) by Simpson's rule split at the function's
// jumps, and the band-limited variant's moments at (mean, variance) points on lavapipe.
#pragma once

#include "blc/compiler.hpp"

#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace blc::test {

// The standard normal density and distribution function.
inline double normalPdf(double x) {
    return std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi);
}
inline double normalCdf(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

// Where a function jumps or kinks within [lo, hi].
using Breaks = std::function<std::vector<double>(double, double)>;
std::vector<double> none(double, double);
std::vector<double> integers(double lo, double hi);
Breaks at(std::vector<double> points);

// E[f(X)] and Var[f(X)] for X ~ N(m, s^2), over m +- 12 s (cut at `lowest`, the end of f's
// domain).
std::pair<double, double> quadrature(const std::function<double(double)>& f, double m, double s,
                                     const Breaks& breaks, double lowest = -INFINITY);

// The same for X of Yang & Barnes' tent density of variance v around m (half-width sqrt(6 v)).
std::pair<double, double> tentQuadrature(const std::function<double(double)>& f, double m, double v,
                                         const Breaks& breaks);

// The same for X uniform on m +- sqrt(3 v), the box of variance v.
std::pair<double, double> boxQuadrature(const std::function<double(double)>& f, double m, double v,
                                        const Breaks& breaks);

// Options of the band-limited kernel under a rule set.
CompileOptions bandlimited(const char* rules = "blc");

// The band-limited variant of `glsl` (the body of float shade(float x)) at (m, v) points:
// (mean, variance) per point.
std::vector<std::pair<float, float>> moments(const std::string& glsl, const char* rules,
                                             const std::vector<std::pair<double, double>>& points);

// A point of a vec2 input: its components' means and (independent) variances.
struct Point2 {
    double mx, my, vx, vy;
};

// The same for `body`, the body of float shade(vec2 p).
std::vector<std::pair<double, double>> moments2(const std::string& body, const char* rules,
                                                const std::vector<Point2>& points);

}  // namespace blc::test
