// The error-versus-time plot: time relative to the original on a logarithmic axis, rms_8bit on
// a linear one; supersampling as a line through its sample counts, each variant a labelled dot.
#include "bench/svg_style.hpp"
#include "blc/bench.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace blc::bench {
namespace {

constexpr double kWidth = 640;
constexpr double kHeight = 400;
constexpr double kLeft = 60;
constexpr double kRight = 20;
constexpr double kTop = 20;
constexpr double kBottom = 50;

std::string number(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", v);
    return text;
}

}  // namespace

std::string errorTimePlot(const SceneResult& scene) {
    double lowTime = INFINITY;
    double highTime = 0.0;
    double highError = 0.0;
    for (const MethodResult& m : scene.methods) {
        lowTime = std::min(lowTime, m.timeRatio);
        highTime = std::max(highTime, m.timeRatio);
        highError = std::max(highError, m.rms8);
    }
    // Whole powers of two around the times; the error axis from 0.
    const double lo = std::floor(std::log2(std::max(lowTime, 1e-3)));
    const double hi = std::max(std::ceil(std::log2(std::max(highTime, 1e-3))), lo + 1);
    const double top = highError > 0.0 ? highError * 1.1 : 1.0;
    auto x = [&](double time) {
        return kLeft + (std::log2(time) - lo) / (hi - lo) * (kWidth - kLeft - kRight);
    };
    auto y = [&](double error) { return kTop + (1.0 - error / top) * (kHeight - kTop - kBottom); };
    std::ostringstream svg;
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\""
        << kHeight << "\" viewBox=\"0 0 " << kWidth << ' ' << kHeight
        << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
        << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    // Axes, ticks and labels.
    const double bottom = kHeight - kBottom;
    svg << "<path d=\"M" << kLeft << ' ' << kTop << " V" << bottom << " H" << kWidth - kRight
        << "\" stroke=\"black\" fill=\"none\"/>\n";
    for (double e = lo; e <= hi; ++e) {
        const double px = x(std::exp2(e));
        svg << "<line x1=\"" << number(px) << "\" y1=\"" << bottom << "\" x2=\"" << number(px)
            << "\" y2=\"" << bottom + 5 << "\" stroke=\"black\"/><text x=\"" << number(px)
            << "\" y=\"" << bottom + 18 << "\" text-anchor=\"middle\">" << std::exp2(e)
            << "x</text>\n";
    }
    for (int k = 0; k <= 4; ++k) {
        const double error = top * k / 4.0;
        char label[32];
        std::snprintf(label, sizeof label, "%.3f", error);
        svg << "<line x1=\"" << kLeft - 5 << "\" y1=\"" << number(y(error)) << "\" x2=\"" << kLeft
            << "\" y2=\"" << number(y(error)) << "\" stroke=\"black\"/><text x=\"" << kLeft - 8
            << "\" y=\"" << number(y(error) + 4) << "\" text-anchor=\"end\">" << label
            << "</text>\n";
    }
    svg << "<text x=\"" << (kLeft + kWidth - kRight) / 2 << "\" y=\"" << kHeight - 10
        << "\" text-anchor=\"middle\">time relative to the original</text>\n"
        << "<text transform=\"translate(14 " << (kTop + bottom) / 2
        << ") rotate(-90)\" text-anchor=\"middle\">rms_8bit against ground truth</text>\n";
    // Supersampling.
    svg << "<polyline fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"2\" points=\"";
    for (const std::size_t i : scene.curve)
        svg << number(x(scene.methods[i].timeRatio)) << ',' << number(y(scene.methods[i].rms8))
            << ' ';
    svg << "\"/>\n";
    for (const std::size_t i : scene.curve) {
        const MethodResult& m = scene.methods[i];
        svg << "<circle cx=\"" << number(x(m.timeRatio)) << "\" cy=\"" << number(y(m.rms8))
            << "\" r=\"4\" fill=\"#1f77b4\"><title>" << m.method << "</title></circle><text x=\""
            << number(x(m.timeRatio) + 6) << "\" y=\"" << number(y(m.rms8) - 6) << "\" fill=\""
            << "#1f77b4\">" << m.spp << "</text>\n";
    }
    // The variants.
    std::size_t colour = 0;
    for (const VariantComparison& v : scene.variants) {
        const MethodResult& m = scene.methods[v.method];
        const char* c = kCurveColours[colour++ % std::size(kCurveColours)];
        svg << "<rect x=\"" << number(x(m.timeRatio) - 5) << "\" y=\"" << number(y(m.rms8) - 5)
            << "\" width=\"10\" height=\"10\" fill=\"" << c << "\"><title>" << m.method
            << "</title></rect><text x=\"" << number(x(m.timeRatio) + 8) << "\" y=\""
            << number(y(m.rms8) + 14) << "\" fill=\"" << c << "\">" << m.method << "</text>\n";
    }
    svg << "<text x=\"" << kWidth - kRight << "\" y=\"" << kTop + 10
        << "\" text-anchor=\"end\" fill=\"#1f77b4\">supersampling (spp)</text>\n</svg>";
    return svg.str();
}

}  // namespace blc::bench
