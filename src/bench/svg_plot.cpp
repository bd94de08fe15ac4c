// The error-versus-time plot: time relative to the original and rms_8bit, both on logarithmic
// axes; supersampling as a line through its sample counts, each variant a square in its colour,
// named in a legend beside the axes, and ground truth's own noise as a dashed line.
#include "bench/svg_style.hpp"
#include "blc/bench.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string_view>
#include <utility>

namespace blc::bench {
namespace {

constexpr double kWidth = 760;
constexpr double kHeight = 420;
constexpr double kLeft = 64;
constexpr double kLegend = 210;  // the legend's column, right of the axes
constexpr double kTop = 36;
constexpr double kBottom = 50;

std::string number(double v) { return svgNumber(v, 5); }

// The rule sets that ship with blc and the benchmark's named variants, each pinned to its own
// palette entry so that the published plots never share a colour among them; the ten that
// bench/run.sh measured first take the ten most distinct.
constexpr std::pair<std::string_view, std::size_t> kPinned[] = {{"blc", 0},
                                                                {"yb18", 1},
                                                                {"li20", 2},
                                                                {"li20:box", 3},
                                                                {"dorn", 4},
                                                                {"mc:16", 5},
                                                                {"specular_taylor", 6},
                                                                {"tuned", 7},
                                                                {"blc:independent", 8},
                                                                {"tuned_ss16", 9},
                                                                {"li20:tent", 10},
                                                                {"blc:linear", 11},
                                                                {"specular_gh", 12}};

// The end of a point's opening tag, outlined where it is on the Pareto front, and its tooltip.
std::string frontAndTitle(const MethodResult& m) {
    return (m.pareto ? " stroke=\"black\" stroke-width=\"1.5\"" : std::string()) + "><title>" +
           escapeMarkup(m.method) + ": " + svgNumber(m.rms8, 3) + " at " +
           svgNumber(m.timeRatio, 3) + "x</title>";
}

}  // namespace

std::string methodColour(const std::string& method) {
    // The original is supersampling's first point.
    if (method == "original") return kSupersamplingColour;
    if (method.starts_with("ss") && method.size() > 2 &&
        method.find_first_not_of("0123456789", 2) == std::string::npos)
        return kSupersamplingColour;
    for (const auto& [name, index] : kPinned)
        if (name == method) return kMethodColours[index];
    // FNV-1a: the same name gives the same colour in every run and on every machine.
    std::uint64_t hash = 0xcbf29ce484222325ULL;
    for (const char c : method) hash = (hash ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
    return kOtherColours[hash % std::size(kOtherColours)];
}

std::vector<double> logTicks(double low, double high) {
    std::vector<double> ticks;
    if (!(low > 0.0) || !(high >= low)) return ticks;
    const int first = static_cast<int>(std::floor(std::log10(low)));
    const int last = static_cast<int>(std::ceil(std::log10(high)));
    // A relative slack, so that 0.1 counts as within [0.1, 1] in spite of rounding.
    auto within = [&](double v) { return v >= low * (1 - 1e-9) && v <= high * (1 + 1e-9); };
    for (const auto& steps :
         {std::vector<double>{1, 2, 5}, std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9}}) {
        ticks.clear();
        for (int k = first; k <= last; ++k)
            for (const double step : steps) {
                // Through the text "%g" writes, so that 0.3 is 0.3 and not 0.30000000000000004.
                const double v = std::stod(svgNumber(step * std::pow(10.0, k), 6));
                if (within(v)) ticks.push_back(v);
            }
        if (ticks.size() >= 3) break;
    }
    return ticks;
}

std::string errorTimePlot(const SceneResult& scene) {
    double lowTime = INFINITY;
    double highTime = 0.0;
    double lowError = scene.groundTruthError > 0.0 ? scene.groundTruthError : INFINITY;
    double highError = scene.groundTruthError;
    for (const MethodResult& m : scene.methods) {
        lowTime = std::min(lowTime, m.timeRatio);
        highTime = std::max(highTime, m.timeRatio);
        if (m.rms8 > 0.0) lowError = std::min(lowError, m.rms8);
        highError = std::max(highError, m.rms8);
    }
    if (!std::isfinite(lowError) || highError <= 0.0) {
        lowError = 0.01;
        highError = 1.0;
    }
    // Whole powers of two around the times; a little room above and below the errors.
    const double lo = std::floor(std::log2(std::max(lowTime, 1e-3)));
    const double hi = std::max(std::ceil(std::log2(std::max(highTime, 1e-3))), lo + 1);
    const double errorLo = std::log10(lowError / 1.25);
    const double errorHi = std::max(std::log10(highError * 1.25), errorLo + 0.3);
    const double right = kWidth - kLegend;
    const double bottom = kHeight - kBottom;
    auto x = [&](double time) {
        return kLeft + (std::log2(time) - lo) / (hi - lo) * (right - kLeft);
    };
    // An error of 0 (an image equal to ground truth) sits on the axis.
    auto y = [&](double error) {
        const double e = std::clamp(std::log10(std::max(error, 1e-12)), errorLo, errorHi);
        return kTop + (errorHi - e) / (errorHi - errorLo) * (bottom - kTop);
    };
    std::ostringstream svg;
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\""
        << kHeight << "\" viewBox=\"0 0 " << kWidth << ' ' << kHeight
        << "\" font-family=\"sans-serif\" font-size=\"12\">\n<title>" << escapeMarkup(scene.name)
        << ": error against time</title>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
        << "<text x=\"" << kLeft << "\" y=\"22\" font-size=\"15\" font-weight=\"bold\">"
        << escapeMarkup(scene.name) << "</text>\n";
    // Axes, ticks and labels.
    svg << "<path d=\"M" << kLeft << ' ' << kTop << " V" << bottom << " H" << right
        << "\" stroke=\"black\" fill=\"none\"/>\n";
    for (double e = lo; e <= hi; ++e) {
        const std::string px = number(x(std::exp2(e)));
        svg << "<line x1=\"" << px << "\" y1=\"" << bottom << "\" x2=\"" << px << "\" y2=\""
            << bottom + 5 << "\" stroke=\"black\"/><text x=\"" << px << "\" y=\"" << bottom + 18
            << "\" text-anchor=\"middle\">" << svgNumber(std::exp2(e), 6) << "x</text>\n";
    }
    for (const double tick : logTicks(std::pow(10.0, errorLo), std::pow(10.0, errorHi))) {
        const std::string py = number(y(tick));
        svg << "<line x1=\"" << kLeft - 5 << "\" y1=\"" << py << "\" x2=\"" << right << "\" y2=\""
            << py << "\" stroke=\"#e4e4e4\"/><line x1=\"" << kLeft - 5 << "\" y1=\"" << py
            << "\" x2=\"" << kLeft << "\" y2=\"" << py << "\" stroke=\"black\"/><text x=\""
            << kLeft - 8 << "\" y=\"" << number(y(tick) + 4) << "\" text-anchor=\"end\">"
            << svgNumber(tick, 6) << "</text>\n";
    }
    svg << "<text x=\"" << (kLeft + right) / 2 << "\" y=\"" << kHeight - 10
        << "\" text-anchor=\"middle\">time relative to the original</text>\n"
        << "<text transform=\"translate(14 " << (kTop + bottom) / 2
        << ") rotate(-90)\" text-anchor=\"middle\">rms_8bit against ground truth</text>\n";
    // Ground truth's standard error: no method's measured error means much below it.
    if (scene.groundTruthError > 0.0)
        svg << "<line x1=\"" << kLeft << "\" y1=\"" << number(y(scene.groundTruthError))
            << "\" x2=\"" << right << "\" y2=\"" << number(y(scene.groundTruthError))
            << "\" stroke=\"#555\" stroke-dasharray=\"6 4\"/>\n";
    // Supersampling, its points labelled with their sample counts.
    svg << "<polyline fill=\"none\" stroke=\"" << kSupersamplingColour
        << "\" stroke-width=\"2\" points=\"";
    for (const std::size_t i : scene.curve)
        svg << number(x(scene.methods[i].timeRatio)) << ',' << number(y(scene.methods[i].rms8))
            << ' ';
    svg << "\"/>\n";
    for (const std::size_t i : scene.curve) {
        const MethodResult& m = scene.methods[i];
        svg << "<circle cx=\"" << number(x(m.timeRatio)) << "\" cy=\"" << number(y(m.rms8))
            << "\" r=\"4\" fill=\"" << kSupersamplingColour << "\"" << frontAndTitle(m)
            << "</circle><text x=\"" << number(x(m.timeRatio) - 4) << "\" y=\""
            << number(y(m.rms8) - 7) << "\" font-size=\"10\" text-anchor=\"end\" fill=\""
            << kSupersamplingColour << "\">" << m.spp << "</text>\n";
    }
    // The variants, then the legend: one line per variant, in their order.
    for (const VariantComparison& v : scene.variants) {
        const MethodResult& m = scene.methods[v.method];
        svg << "<rect x=\"" << number(x(m.timeRatio) - 5) << "\" y=\"" << number(y(m.rms8) - 5)
            << "\" width=\"10\" height=\"10\" fill=\"" << methodColour(m.method) << "\""
            << frontAndTitle(m) << "</rect>\n";
    }
    const double lx = right + 20;
    double ly = kTop + 6;
    svg << "<line x1=\"" << lx << "\" y1=\"" << ly << "\" x2=\"" << lx + 16 << "\" y2=\"" << ly
        << "\" stroke=\"" << kSupersamplingColour << "\" stroke-width=\"2\"/><circle cx=\""
        << lx + 8 << "\" cy=\"" << ly << "\" r=\"4\" fill=\"" << kSupersamplingColour
        << "\"/><text x=\"" << lx + 24 << "\" y=\"" << ly + 4
        << "\">supersampling (spp)</text>\n<text x=\"" << lx + 24 << "\" y=\"" << ly + 18
        << "\" font-size=\"10\">1 spp: the original</text>\n";
    ly += 14;
    for (const VariantComparison& v : scene.variants) {
        const MethodResult& m = scene.methods[v.method];
        ly += 18;
        svg << "<rect x=\"" << lx + 3 << "\" y=\"" << ly - 5
            << "\" width=\"10\" height=\"10\" fill=\"" << methodColour(m.method) << "\"/><text x=\""
            << lx + 24 << "\" y=\"" << ly + 4 << "\">" << escapeMarkup(m.method) << "</text>\n";
    }
    ly += 18;
    svg << "<line x1=\"" << lx << "\" y1=\"" << ly << "\" x2=\"" << lx + 16 << "\" y2=\"" << ly
        << "\" stroke=\"#555\" stroke-dasharray=\"6 4\"/><text x=\"" << lx + 24 << "\" y=\""
        << ly + 4 << "\">ground truth's std. error</text>\n";
    ly += 18;
    svg << "<rect x=\"" << lx + 3 << "\" y=\"" << ly - 5
        << "\" width=\"10\" height=\"10\" fill=\"white\" stroke=\"black\" stroke-width=\"1.5\"/>"
        << "<text x=\"" << lx + 24 << "\" y=\"" << ly + 4 << "\">outlined: Pareto front</text>\n"
        << "</svg>";
    return svg.str();
}

}  // namespace blc::bench
