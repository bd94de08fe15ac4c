#include "blc/bench.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace blc::bench {
namespace {

std::string format(const char* pattern, double value) {
    char text[64];
    std::snprintf(text, sizeof text, pattern, value);
    return text;
}

std::string equalErrorText(const EqualError& e) {
    if (e.belowCurve) return "1 (no better than the original)";
    return (e.reached ? "" : "> ") + format("%.1f", e.spp);
}

// The ratio, flagged where the variant is worse than the unfiltered shader.
std::string originalText(double ratio) {
    return format("%.2f", ratio) + (ratio > 1.0 ? " (worse)" : "");
}

std::string speedupText(const EqualError& e) {
    return (e.reached ? "" : "> ") + format("%.2fx", e.speedup);
}

// Over the suite, per variant name: the geometric mean of the equal-time error ratios, the median
// equal-error speed-up, and on how many scenes the variant is on the Pareto front.
struct Summary {
    std::string method;
    std::vector<double> errorRatios;
    std::vector<double> speedups;
    unsigned onFront = 0;
    unsigned noWorse = 0;  // scenes where its error is at most the original shader's
    unsigned scenes = 0;
};

// The variant's error over the unfiltered shader's in the same scene (above 1: worse than not
// filtering at all); 0 where the scene has no original.
double errorOverOriginal(const SceneResult& scene, const MethodResult& m) {
    for (const MethodResult& o : scene.methods)
        if (o.method == "original") return o.rms8 > 0.0 ? m.rms8 / o.rms8 : 0.0;
    return 0.0;
}

std::vector<Summary> summarize(const std::vector<SceneResult>& scenes) {
    std::vector<Summary> summaries;
    for (const SceneResult& scene : scenes)
        for (const VariantComparison& v : scene.variants) {
            const MethodResult& m = scene.methods[v.method];
            auto s = std::find_if(summaries.begin(), summaries.end(),
                                  [&](const Summary& x) { return x.method == m.method; });
            if (s == summaries.end()) {
                summaries.emplace_back();
                summaries.back().method = m.method;
                s = summaries.end() - 1;
            }
            s->errorRatios.push_back(v.equalTime.errorRatio);
            s->speedups.push_back(v.equalError.speedup);
            s->onFront += m.pareto ? 1 : 0;
            s->noWorse += errorOverOriginal(scene, m) <= 1.0 ? 1 : 0;
            ++s->scenes;
        }
    return summaries;
}

double geometricMean(const std::vector<double>& values) {
    double sum = 0.0;
    for (const double v : values) sum += std::log(v);
    return std::exp(sum / static_cast<double>(values.size()));
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::string escapeHtml(const std::string& text) {
    std::string out;
    for (const char c : text) {
        if (c == '<')
            out += "&lt;";
        else if (c == '>')
            out += "&gt;";
        else if (c == '&')
            out += "&amp;";
        else if (c == '"')
            out += "&quot;";
        else
            out += c;
    }
    return out;
}

std::string join(const std::vector<std::string>& parts, const std::string& separator) {
    std::string out;
    for (std::size_t i = 0; i < parts.size(); ++i) out += (i == 0 ? "" : separator) + parts[i];
    return out;
}

// The suite's verdict per variant, in results.md and at the top of index.html.
const std::vector<std::string> kVerdictHeader = {
    "variant",
    "scenes",
    "error ratio of supersampling at equal time (geometric mean)",
    "speed-up at equal error (median)",
    "on the Pareto front",
    "no worse than the original"};

std::vector<std::string> verdictCells(const Summary& s) {
    const std::string of = " of " + std::to_string(s.scenes);
    return {s.method,
            std::to_string(s.scenes),
            format("%.2f", geometricMean(s.errorRatios)),
            format("%.2fx", median(s.speedups)),
            std::to_string(s.onFront) + of,
            std::to_string(s.noWorse) + of};
}

std::string sceneAnchor(const std::string& scene) { return "scene-" + escapeHtml(scene); }

// The top of the page: each variant's verdict over the suite (as results.md's first table), then
// per scene, linked to its section, its most accurate variant, its best against supersampling
// at equal time, and every variant worse than the unfiltered shader.
void htmlSummary(std::ostream& out, const std::vector<SceneResult>& scenes) {
    out << "<h2>Summary</h2>\n<table><tr><th>" << join(kVerdictHeader, "</th><th>")
        << "</th></tr>\n";
    for (const Summary& s : summarize(scenes)) {
        std::vector<std::string> cells = verdictCells(s);
        for (std::string& c : cells) c = escapeHtml(c);
        out << "<tr><td>" << join(cells, "</td><td>") << "</td></tr>\n";
    }
    out << "</table>\n<table><tr><th>scene</th><th>most accurate variant (error)</th><th>best "
           "at equal time (supersampling's error over its)</th><th>worse than the "
           "original</th></tr>\n";
    for (const SceneResult& scene : scenes) {
        const VariantComparison* accurate = nullptr;
        const VariantComparison* atEqualTime = nullptr;
        std::vector<std::string> worse;
        for (const VariantComparison& v : scene.variants) {
            const MethodResult& m = scene.methods[v.method];
            if (accurate == nullptr || m.rms8 < scene.methods[accurate->method].rms8) accurate = &v;
            if (atEqualTime == nullptr ||
                v.equalTime.errorRatio > atEqualTime->equalTime.errorRatio)
                atEqualTime = &v;
            if (errorOverOriginal(scene, m) > 1.0) worse.push_back(m.method);
        }
        out << "<tr><td><a href=\"#" << sceneAnchor(scene.name) << "\">" << escapeHtml(scene.name)
            << "</a></td>";
        if (accurate == nullptr) {
            out << "<td></td><td></td><td></td></tr>\n";
            continue;
        }
        const MethodResult& best = scene.methods[accurate->method];
        out << "<td>" << escapeHtml(best.method) << " (" << format("%.4f", best.rms8)
            << ")</td><td>" << escapeHtml(scene.methods[atEqualTime->method].method) << " ("
            << format("%.2f", atEqualTime->equalTime.errorRatio) << ")</td><td>"
            << (worse.empty() ? "none" : escapeHtml(join(worse, ", "))) << "</td></tr>\n";
    }
    out << "</table>\n";
}

}  // namespace

void compare(SceneResult& scene) {
    std::vector<std::pair<double, double>> points;
    for (const MethodResult& m : scene.methods) points.emplace_back(m.timeRatio, m.rms8);
    for (const std::size_t i : paretoFront(points)) scene.methods[i].pareto = true;
    scene.curve.clear();
    for (std::size_t i = 0; i < scene.methods.size(); ++i)
        if (scene.methods[i].supersampling()) scene.curve.push_back(i);
    std::sort(scene.curve.begin(), scene.curve.end(), [&](std::size_t a, std::size_t b) {
        return scene.methods[a].spp < scene.methods[b].spp;
    });
    std::vector<CurvePoint> curve;
    for (const std::size_t i : scene.curve) {
        const MethodResult& m = scene.methods[i];
        curve.push_back({static_cast<double>(m.spp), m.timeRatio, m.rms8});
    }
    scene.variants.clear();
    for (std::size_t i = 0; i < scene.methods.size(); ++i) {
        const MethodResult& m = scene.methods[i];
        if (m.supersampling()) continue;
        scene.variants.push_back(
            {i, equalTime(curve, m.timeRatio, m.rms8), equalError(curve, m.rms8, m.timeRatio)});
    }
}

std::string csvReport(const std::vector<SceneResult>& scenes) {
    std::ostringstream out;
    out << "scene,method,spp,rms,rms_8bit,psnr_db,frame_ms,time_ratio,compile_ms,pareto,"
           "equal_time_spp,equal_time_error_ratio,equal_error_spp,equal_error_reached,"
           "equal_error_speedup,error_over_original\n";
    for (const SceneResult& scene : scenes)
        for (std::size_t i = 0; i < scene.methods.size(); ++i) {
            const MethodResult& m = scene.methods[i];
            out << scene.name << ',' << m.method << ',' << m.spp << ',' << format("%.6f", m.rms)
                << ',' << format("%.6f", m.rms8) << ',' << format("%.3f", m.psnr) << ','
                << format("%.4f", m.frameSeconds * 1e3) << ',' << format("%.3f", m.timeRatio) << ','
                << format("%.1f", m.compileSeconds * 1e3) << ',' << (m.pareto ? 1 : 0);
            const auto v = std::find_if(scene.variants.begin(), scene.variants.end(),
                                        [&](const VariantComparison& c) { return c.method == i; });
            if (v == scene.variants.end()) {
                out << ",,,,,,\n";
                continue;
            }
            out << ',' << scene.methods[scene.curve[v->equalTime.point]].spp << ','
                << format("%.3f", v->equalTime.errorRatio) << ','
                << format("%.2f", v->equalError.spp) << ',' << (v->equalError.reached ? 1 : 0)
                << ',' << format("%.3f", v->equalError.speedup) << ','
                << format("%.3f", errorOverOriginal(scene, m)) << '\n';
        }
    return out.str();
}

std::string markdownReport(const std::vector<SceneResult>& scenes, const BenchSettings& settings) {
    std::ostringstream out;
    out << "Measured by `blc bench` on " << settings.device << ": " << settings.width << " x "
        << settings.height << " pixels, sigma " << settings.sigma << " px, error rms_8bit against "
        << settings.groundTruthSamples
        << "-sample ground truth, times relative to the original in the same run.\n\n";
    out << "| " << join(kVerdictHeader, " | ") << " |\n|---|---|---|---|---|---|\n";
    for (const Summary& s : summarize(scenes))
        out << "| " << join(verdictCells(s), " | ") << " |\n";
    out << "\n| scene | variant | error | time | supersampling at equal time | its error | "
           "spp for equal error | speed-up | error over the original's | ground truth's standard "
           "error |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const SceneResult& scene : scenes)
        for (const VariantComparison& v : scene.variants) {
            const MethodResult& m = scene.methods[v.method];
            const MethodResult& ss = scene.methods[scene.curve[v.equalTime.point]];
            out << "| " << scene.name << " | " << m.method << " | " << format("%.4f", m.rms8)
                << " | " << format("%.1fx", m.timeRatio) << " | " << ss.method << " | "
                << format("%.4f", ss.rms8) << " | " << equalErrorText(v.equalError) << " | "
                << speedupText(v.equalError) << " | " << originalText(errorOverOriginal(scene, m))
                << " | " << format("%.4f", scene.groundTruthError) << " |\n";
        }
    out << "\n| scene | method | rms_8bit | rms | PSNR | time | ms per frame | compile ms | "
           "Pareto |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const SceneResult& scene : scenes)
        for (const MethodResult& m : scene.methods)
            out << "| " << scene.name << " | " << m.method << " | " << format("%.4f", m.rms8)
                << " | " << format("%.4f", m.rms) << " | " << format("%.1f dB", m.psnr) << " | "
                << format("%.1fx", m.timeRatio) << " | " << format("%.3f", m.frameSeconds * 1e3)
                << " | " << format("%.0f", m.compileSeconds * 1e3) << " | "
                << (m.pareto ? "yes" : "") << " |\n";
    return out.str();
}

std::string htmlReport(const std::vector<SceneResult>& scenes, const BenchSettings& settings) {
    // Images at their own size, or enlarged by a whole factor up to 480 px wide, each pixel a
    // square block: scaling by any other factor adds a moire of its own to the patterns.
    const unsigned zoom = std::max(1U, 480U / std::max(1U, settings.width));
    std::ostringstream out;
    out << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>blc bench</title>\n"
        << "<style>body{font-family:sans-serif;margin:2em;max-width:80em}"
           "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;"
           "padding:2px 8px;text-align:right}th{background:#eee}figure{display:inline-block;"
           "margin:4px;text-align:center}figure img{display:block}"
           "figcaption{font-size:small;max-width:"
        << zoom * settings.width << "px}</style></head><body>\n"
        << "<h1>blc bench</h1>\n<p>" << escapeHtml(settings.device) << ", " << settings.width
        << " &times; " << settings.height << " pixels, &sigma; = " << settings.sigma
        << " px; error rms_8bit against " << settings.groundTruthSamples
        << "-sample ground truth; times relative to the original in the same run.</p>\n";
    htmlSummary(out, scenes);
    for (const SceneResult& scene : scenes) {
        out << "<h2 id=\"" << sceneAnchor(scene.name) << "\">" << escapeHtml(scene.name)
            << "</h2>\n";
        auto figure = [&](const std::string& image, const std::string& caption) {
            out << "<figure><img src=\"" << escapeHtml(image) << "\" alt=\"" << escapeHtml(caption)
                << "\" width=\"" << zoom * settings.width << "\" height=\""
                << zoom * settings.height << "\""
                << (zoom > 1 ? " style=\"image-rendering:pixelated\"" : "") << "><figcaption>"
                << escapeHtml(caption) << "</figcaption></figure>";
        };
        // The original, supersampling at the first variant's equal time, the variants, truth.
        std::vector<std::size_t> shown = {scene.curve.front()};
        if (!scene.variants.empty())
            shown.push_back(scene.curve[scene.variants.front().equalTime.point]);
        for (const VariantComparison& v : scene.variants) shown.push_back(v.method);
        shown.erase(std::unique(shown.begin(), shown.end()), shown.end());
        out << "<div>";
        for (const std::size_t i : shown) {
            const MethodResult& m = scene.methods[i];
            figure(m.image, m.method + ": error " + format("%.4f", m.rms8) + " (rms_8bit), " +
                                format("%.1fx", m.timeRatio) + " the original's time");
        }
        figure(scene.groundTruthImage,
               "ground truth (standard error " + format("%.4f", scene.groundTruthError) + ")");
        out << "</div>\n<div>";
        for (const std::size_t i : shown)
            figure(scene.methods[i].heatmap, scene.methods[i].method + " error (white = " +
                                                 format("%g", scene.heatmapScale) + ")");
        out << "</div>\n"
            << errorTimePlot(scene) << "\n<table><tr><th>method</th><th>rms_8bit"
            << "</th><th>PSNR</th><th>time</th><th>compile</th><th>Pareto</th></tr>\n";
        for (const MethodResult& m : scene.methods)
            out << "<tr><td>" << escapeHtml(m.method) << "</td><td>" << format("%.4f", m.rms8)
                << "</td><td>" << format("%.1f dB", m.psnr) << "</td><td>"
                << format("%.1fx", m.timeRatio) << "</td><td>"
                << format("%.0f ms", m.compileSeconds * 1e3) << "</td><td>"
                << (m.pareto ? "yes" : "") << "</td></tr>\n";
        out << "</table>\n";
    }
    out << "</body></html>\n";
    return out.str();
}

}  // namespace blc::bench
