// The kernel figure: quadrature for the exact curves, the largest errors, and the plot, three
// panels of E[f(X)] against the mean.
#include "bench/svg_style.hpp"
#include "blc/bench.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>

namespace blc::bench {
namespace {

constexpr double kPanelWidth = 360;
constexpr double kHeight = 300;
constexpr double kLeft = 60;
constexpr double kRight = 15;
constexpr double kTop = 30;
constexpr double kBottom = 60;
std::string number(double v, int digits = 3) { return svgNumber(v, digits); }

}  // namespace

double gaussianExpectation(double (*f)(double), double m, double v) {
    if (v <= 0.0) return f(m);
    // 5-point Gauss-Legendre on 2400 panels of 0.01 sd: far finer than any of the figure's
    // functions varies at v <= 1.
    const double nodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                             0.9061798459386640};
    const double weights[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                               0.4786286704993665, 0.2369268850561891};
    const double s = std::sqrt(v);
    const int panels = 2400;
    const double width = 24.0 / panels;
    double total = 0.0;
    for (int p = 0; p < panels; ++p) {
        const double centre = -12.0 + (p + 0.5) * width;
        for (int k = 0; k < 5; ++k) {
            const double z = centre + 0.5 * width * nodes[k];
            total += weights[k] * f(m + s * z) * std::exp(-0.5 * z * z);
        }
    }
    return total * 0.5 * width / std::sqrt(2.0 * M_PI);
}

double largestError(const KernelPanel& panel, const KernelCurve& curve) {
    double largest = 0.0;
    for (std::size_t i = 0; i < panel.exact.size(); ++i)
        largest = std::max(largest, std::abs(curve.values[i] - panel.exact[i]));
    return largest;
}

std::string kernelPlot(const std::vector<KernelPanel>& panels, double variance) {
    const double width = kPanelWidth * static_cast<double>(panels.size());
    std::ostringstream svg;
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\""
        << kHeight << "\" viewBox=\"0 0 " << width << ' ' << kHeight
        << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
        << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    for (std::size_t p = 0; p < panels.size(); ++p) {
        const KernelPanel& panel = panels[p];
        double lo = *std::min_element(panel.exact.begin(), panel.exact.end());
        double hi = *std::max_element(panel.exact.begin(), panel.exact.end());
        for (const KernelCurve& c : panel.curves)
            for (const double y : c.values) {
                lo = std::min(lo, y);
                hi = std::max(hi, y);
            }
        if (hi <= lo) hi = lo + 1.0;
        const double x0 = kPanelWidth * static_cast<double>(p) + kLeft;
        const double x1 = kPanelWidth * static_cast<double>(p + 1) - kRight;
        const double bottom = kHeight - kBottom;
        const double m0 = panel.means.front();
        const double m1 = panel.means.back();
        auto x = [&](double m) { return x0 + (m - m0) / (m1 - m0) * (x1 - x0); };
        auto y = [&](double value) { return kTop + (hi - value) / (hi - lo) * (bottom - kTop); };
        svg << "<text x=\"" << number((x0 + x1) / 2) << "\" y=\"18\" text-anchor=\"middle\">"
            << panel.function << ", v = " << number(variance) << "</text>\n"
            << "<path d=\"M" << x0 << ' ' << kTop << " V" << bottom << " H" << x1
            << "\" stroke=\"black\" fill=\"none\"/>\n";
        for (const double tick : {lo, 0.5 * (lo + hi), hi})
            svg << "<text x=\"" << x0 - 4 << "\" y=\"" << number(y(tick) + 4)
                << "\" text-anchor=\"end\">" << number(tick) << "</text>\n";
        for (const double tick : {m0, 0.5 * (m0 + m1), m1})
            svg << "<text x=\"" << number(x(tick)) << "\" y=\"" << bottom + 16
                << "\" text-anchor=\"middle\">" << number(tick) << "</text>\n";
        svg << "<text x=\"" << number((x0 + x1) / 2) << "\" y=\"" << bottom + 30
            << "\" text-anchor=\"middle\">mean m</text>\n";
        auto polyline = [&](const std::vector<double>& values, const std::string& colour,
                            double stroke) {
            svg << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << stroke
                << "\" points=\"";
            for (std::size_t i = 0; i < values.size(); ++i)
                svg << number(x(panel.means[i])) << ',' << number(y(values[i])) << ' ';
            svg << "\"/>\n";
        };
        polyline(panel.exact, "black", 2.5);
        for (std::size_t c = 0; c < panel.curves.size(); ++c)
            polyline(panel.curves[c].values, methodColour(panel.curves[c].label), 1.2);
        // The legend, under the axis: exact, then each set with its largest error.
        double lx = x0;
        const double ly = bottom + 46;
        svg << "<text x=\"" << lx << "\" y=\"" << ly << "\" font-size=\"10\">exact</text>\n";
        for (std::size_t c = 0; c < panel.curves.size(); ++c) {
            lx += c == 0 ? 34 : 78;
            svg << "<text x=\"" << number(lx) << "\" y=\"" << ly << "\" font-size=\"10\" fill=\""
                << methodColour(panel.curves[c].label) << "\">" << panel.curves[c].label << ' '
                << number(largestError(panel, panel.curves[c])) << "</text>\n";
        }
    }
    svg << "</svg>\n";
    return svg.str();
}

std::string kernelTable(const std::vector<KernelPanel>& panels, double variance) {
    std::ostringstream md;
    if (panels.empty()) return "";
    md << "Largest |error| of E[f(X)] over m in [" << number(panels[0].means.front()) << ", "
       << number(panels[0].means.back()) << "], v = " << number(variance)
       << ", against quadrature:\n\n| function |";
    for (const KernelCurve& c : panels[0].curves) md << ' ' << c.label << " |";
    md << "\n|---|";
    for (std::size_t c = 0; c < panels[0].curves.size(); ++c) md << "---|";
    md << '\n';
    for (const KernelPanel& panel : panels) {
        md << "| " << panel.function << " |";
        for (const KernelCurve& c : panel.curves)
            md << ' ' << number(largestError(panel, c)) << " |";
        md << '\n';
    }
    return md.str();
}

std::string kernelCsv(const std::vector<KernelPanel>& panels) {
    std::ostringstream csv;
    if (panels.empty()) return "";
    csv << "function,m,exact";
    for (const KernelCurve& c : panels[0].curves) csv << ',' << c.label;
    csv << '\n';
    for (const KernelPanel& panel : panels)
        for (std::size_t i = 0; i < panel.means.size(); ++i) {
            csv << '"' << panel.function << "\"," << number(panel.means[i], 7) << ','
                << number(panel.exact[i], 7);
            for (const KernelCurve& c : panel.curves) csv << ',' << number(c.values[i], 7);
            csv << '\n';
        }
    return csv.str();
}

}  // namespace blc::bench
