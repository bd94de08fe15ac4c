// Double-precision reference of the 15 ground-plane benchmark scenes (shaders/README.md): 5 base
// patterns x 3 parallax modes, evaluated at one pixel position. Written from the papers' formulas
// on its own, not from shaders/plane/, so that the numeric tests compare two independent readings.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace blc::test {

enum class Parallax { None, Bumps, Ripples };
enum class Pattern { Checkerboard, Circles, ColorCircles, QuadraticSine, Zigzag };

namespace plane_detail {

// GLSL's built-ins, in double precision.
inline double fract(double x) { return x - std::floor(x); }
inline double step(double edge, double x) { return x < edge ? 0.0 : 1.0; }
inline double sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }
inline double powClamped(double x, double k) { return std::pow(std::max(x, 0.0), k); }

// One shading point: texture coordinates, shading normal N_s and view vector V (unit,
// surface -> eye).
struct Surface {
    glm::dvec2 uv;
    glm::dvec3 normal;
    glm::dvec3 view;
};

// The camera (shaders/README.md): W = 480, eye (0, 0, 50), ground plane z = 0, T/B/N the world
// axes.
inline Surface camera(glm::dvec2 p) {
    const double width = 480.0;
    const glm::dvec3 d(p.x - 0.5 - width / 2.0, p.y - 0.5 + 1.0, width / 2.0);
    const glm::dvec3 r = glm::normalize(glm::dvec3(-d.x, -d.z, -d.y));
    const glm::dvec3 eye(0.0, 0.0, 50.0);
    const glm::dvec3 hit = eye + r * (-50.0 / r.z);
    return Surface{glm::dvec2(hit.x, hit.y), glm::dvec3(0.0, 0.0, 1.0), -r};
}

// The parallax modes (shaders/README.md): h, h_u, h_v; n' = (h_u, h_v, 1); (u', v') = (u, v) + h
// (V.x, V.y).
inline Surface parallax(Surface s, Parallax mode, double heightScale) {
    const double u = s.uv.x;
    const double v = s.uv.y;
    double h = 0.0;
    double hu = 0.0;
    double hv = 0.0;
    switch (mode) {
        case Parallax::None: return s;
        case Parallax::Bumps:
            h = heightScale * std::sin(u) * std::sin(v);
            hu = heightScale * std::cos(u) * std::sin(v);
            hv = heightScale * std::sin(u) * std::cos(v);
            break;
        case Parallax::Ripples: {
            const double rho = std::sqrt(u * u + v * v);
            h = heightScale / 3.0 * std::sin(3.0 * rho);
            hu = heightScale * (u / rho) * std::cos(3.0 * rho);
            hv = heightScale * (v / rho) * std::cos(3.0 * rho);
            break;
        }
    }
    s.normal = glm::normalize(glm::dvec3(hu, hv, 1.0));
    s.uv = glm::dvec2(u + h * s.view.x, v + h * s.view.y);
    return s;
}

// The lighting terms (shaders/README.md).
inline glm::dvec3 lightDirection() { return glm::normalize(glm::dvec3(0.3, 0.8, 1.0)); }

// max(R . V, 0)^k with R = 2 nDotL N_s - L.
inline double specular(const Surface& s, double nDotL, double k) {
    const glm::dvec3 reflected = 2.0 * nDotL * s.normal - lightDirection();
    return powClamped(glm::dot(reflected, s.view), k);
}

// Circle lattice shared by circles and color circles.
constexpr double kSpacing = 20.0;       // D
constexpr double kRadius = 25.0 / 3.0;  // r_c
constexpr double kGap = 5.0 / 3.0;      // g

inline double circleRho(glm::dvec2 uv) {
    const double xm = fract(uv.x / kSpacing) * kSpacing - kGap;
    const double ym = fract(uv.y / kSpacing) * kSpacing - kGap;
    return std::sqrt((xm - kRadius) * (xm - kRadius) + (ym - kRadius) * (ym - kRadius));
}

inline double checkerboard(const Surface& s) {
    const double ln = std::max(glm::dot(lightDirection(), s.normal), 0.0);
    const double sx = step(0.5, fract(s.uv.x / 20.0));
    const double qy = step(0.5, fract(s.uv.y / 20.0));
    const double pattern = sx * qy + (1.0 - sx) * (1.0 - qy);
    return ln * pattern + specular(s, ln, 50.0);
}

inline double circles(const Surface& s) {
    const double ln = std::max(glm::dot(lightDirection(), s.normal), 0.0);
    const double disk = 0.5 - 0.5 * sign(circleRho(s.uv) - kRadius);
    return ln * disk;
}

inline glm::dvec3 colorCircles(const Surface& s) {
    const double u = s.uv.x;
    const double v = s.uv.y;
    const double ln = std::max(glm::dot(lightDirection(), s.normal), 0.0);
    const double lit = ln > 0.0 ? 1.0 : 0.0;  // [LN > 0]
    const double i = std::floor(u / kSpacing);
    const double j = std::floor(v / kSpacing);
    const double radius = (0.8 + 0.1 * std::sin(i + j) + 0.1 * std::cos(i - j)) * kRadius;
    const double disk = 0.5 - 0.5 * sign(circleRho(s.uv) - radius);
    const glm::dvec3 color(0.6 + 0.4 * std::sin(u / 10.0), 0.0, 0.5 + 0.5 * std::cos(v / 10.0));
    return color * ln * disk + glm::dvec3(lit * specular(s, ln, 25.0));
}

inline glm::dvec3 quadraticSine(const Surface& s) {
    const double x = s.uv.x;
    const double y = s.uv.y + 55.0;
    const double a = 3.01;
    const double b = 0.01;
    const double c = 0.01;
    const double w = fract(0.2 * std::sin(x + y) + 0.003 * (a * x * x + b * y * y + c * x * y));
    const glm::dvec3 color = w * glm::dvec3(1.0, 1.0, 1.0) + (1.0 - w) * glm::dvec3(0.0, 0.0, 1.0);
    const double ln = std::max(glm::dot(lightDirection(), s.normal), 0.0);
    const double lit = ln > 0.0 ? 1.0 : 0.0;  // [LN > 0]
    return color * ln + glm::dvec3(lit * specular(s, ln, 25.0));
}

inline glm::dvec3 zigzag(const Surface& s) {
    const double sz = s.uv.x + 0.8 * std::sin(s.uv.y);
    const double m = std::sin(sz) > 0.0 ? 1.0 : 0.0;  // [sin s > 0]
    const double k = 0.5 + 0.5 * std::cos(sz / 2.0);
    const glm::dvec3 c1(1.0, 1.0, 1.0);
    const glm::dvec3 c2(0.3, 0.3, 1.0);
    const glm::dvec3 stripes = m * (c1 + (c2 - c1) * k);
    const double nDotL = glm::dot(lightDirection(), s.normal);  // unclamped in R
    const double d = std::max(nDotL, 0.0);
    const double spec = specular(s, nDotL, 50.0);
    return 0.8 * d * stripes + glm::dvec3(spec + 0.1);
}

}  // namespace plane_detail

// The scene's output at pixel position p (p = (x + 0.5, y + 0.5)); greyscale patterns return
// (g, g, g). heightScale is H: 1 as in Yang & Barnes 2018, 3 as in Li et al. 2020.
inline glm::dvec3 planeScene(Pattern pattern, Parallax parallax, double heightScale, glm::dvec2 p) {
    namespace detail = plane_detail;
    const detail::Surface s = detail::parallax(detail::camera(p), parallax, heightScale);
    switch (pattern) {
        case Pattern::Checkerboard: return glm::dvec3(detail::checkerboard(s));
        case Pattern::Circles: return glm::dvec3(detail::circles(s));
        case Pattern::ColorCircles: return detail::colorCircles(s);
        case Pattern::QuadraticSine: return detail::quadraticSine(s);
        case Pattern::Zigzag: return detail::zigzag(s);
    }
    return glm::dvec3(0.0);
}

}  // namespace blc::test
