#include "quadrature.hpp"

#include "lavapipe.hpp"

#include <algorithm>
#include <numbers>

namespace blc::test {
namespace {

// E[f(X)] and Var[f(X)] for X of the given density over [lo, hi] by Simpson's rule, split at the
// points where f or the density jumps or kinks so that every piece is smooth.
std::pair<double, double> integrate(const std::function<double(double)>& f,
                                    const std::function<double(double)>& density, double lo,
                                    double hi, double scale, std::vector<double> points) {
    std::vector<double> edges = {lo};
    std::sort(points.begin(), points.end());
    for (const double b : points)
        if (b > lo && b < hi) edges.push_back(b);
    edges.push_back(hi);
    double mean = 0.0;
    double second = 0.0;
    for (std::size_t piece = 0; piece + 1 < edges.size(); ++piece) {
        const double a = edges[piece];
        const double b = edges[piece + 1];
        // Enough steps for the density (of width `scale`) and for oscillations of period ~1.
        const int n =
            2 * static_cast<int>(std::max(64.0, 40.0 * (b - a) * (1.0 / scale + 1.0)) / 2);
        const double h = (b - a) / n;
        for (int i = 0; i <= n; ++i) {
            // Ends one ulp inside the piece, so that f takes its value on this side of a jump.
            const double x = std::clamp(a + i * h, std::nextafter(a, b), std::nextafter(b, a));
            const double weight = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
            const double fx = f(x);
            mean += weight * h / 3.0 * fx * density(x);
            second += weight * h / 3.0 * fx * fx * density(x);
        }
    }
    return {mean, std::max(second - mean * mean, 0.0)};
}

}  // namespace

// For X ~ N(m, s^2), over m +- 12 s (cut at `lowest`, the end of f's domain).
std::pair<double, double> quadrature(const std::function<double(double)>& f, double m, double s,
                                     const Breaks& breaks, double lowest) {
    const double lo = std::max(m - 12.0 * s, lowest);
    const double hi = m + 12.0 * s;
    auto density = [&](double x) {
        const double z = (x - m) / s;
        return std::exp(-0.5 * z * z) / (s * std::sqrt(2.0 * std::numbers::pi));
    };
    return integrate(f, density, lo, hi, s, breaks(lo, hi));
}

// For X of Yang & Barnes' tent density of variance v around m: half-width w = sqrt(6 v).
std::pair<double, double> tentQuadrature(const std::function<double(double)>& f, double m, double v,
                                         const Breaks& breaks) {
    const double w = std::sqrt(6.0 * v);
    auto density = [&](double x) { return std::max(w - std::abs(x - m), 0.0) / (w * w); };
    std::vector<double> points = breaks(m - w, m + w);
    points.push_back(m);
    return integrate(f, density, m - w, m + w, w, points);
}

std::pair<double, double> boxQuadrature(const std::function<double(double)>& f, double m, double v,
                                        const Breaks& breaks) {
    const double w = std::sqrt(3.0 * v);
    auto density = [&](double) { return 0.5 / w; };
    return integrate(f, density, m - w, m + w, w, breaks(m - w, m + w));
}

std::vector<double> none(double, double) { return {}; }
std::vector<double> integers(double lo, double hi) {
    std::vector<double> points;
    for (double k = std::ceil(lo); k <= hi; k += 1.0) points.push_back(k);
    return points;
}
Breaks at(std::vector<double> points) {
    return [points](double, double) { return points; };
}

CompileOptions bandlimited(const char* rules) {
    CompileOptions options;
    options.kernel = Kernel::Bandlimited;
    options.rules = *ruleSetFromName(rules);
    return options;
}

std::vector<std::pair<float, float>> moments(const std::string& glsl, const char* rules,
                                             const std::vector<std::pair<double, double>>& points) {
    const CompileResult kernel =
        compileSourceOrFail("float shade(float x) { " + glsl + " }", bandlimited(rules));
    std::vector<float> inputs;
    for (const auto& [m, v] : points)
        inputs.insert(inputs.end(), {static_cast<float>(m), static_cast<float>(v)});
    const std::vector<float> values = evaluateOrFail(kernel, inputs);
    std::vector<std::pair<float, float>> out;
    for (std::size_t i = 0; i < points.size(); ++i)
        out.emplace_back(values[2 * i], values[2 * i + 1]);
    return out;
}

std::vector<std::pair<double, double>> moments2(const std::string& body, const char* rules,
                                                const std::vector<Point2>& points) {
    const CompileResult kernel =
        compileSourceOrFail("float shade(vec2 p) { " + body + " }", bandlimited(rules));
    std::vector<float> inputs;
    for (const Point2& p : points)
        for (const double x : {p.mx, p.my, p.vx, p.vy}) inputs.push_back(static_cast<float>(x));
    const std::vector<float> values = evaluateOrFail(kernel, inputs);
    std::vector<std::pair<double, double>> out;
    for (std::size_t i = 0; i < points.size(); ++i)
        out.emplace_back(values[2 * i], values[2 * i + 1]);
    return out;
}

}  // namespace blc::test
