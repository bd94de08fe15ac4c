#include "blc/bench.hpp"

#include "bench/svg_style.hpp"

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

std::string sceneAnchor(const std::string& scene) { return "scene-" + escapeMarkup(scene); }

// Text for two kinds of page: HTML escapes and tags, Markdown keeps the text and bolds with **.
struct Markup {
    bool html = true;
    std::string text(const std::string& t) const { return html ? escapeMarkup(t) : t; }
    std::string strong(const std::string& t) const {
        return html ? "<strong>" + escapeMarkup(t) + "</strong>" : "**" + t + "**";
    }
    std::string swatch(const std::string& method) const {
        return html ? "<span class=\"swatch\" style=\"background:" + methodColour(method) +
                          "\"></span>"
                    : "";
    }
    std::string method(const std::string& name) const { return swatch(name) + strong(name); }
};

const char* const kTimes = "\xC3\x97";  // ×

std::string times(double v, const char* pattern = "%.2f") { return format(pattern, v) + kTimes; }

// Which variant to use, from the suite's verdicts: the best at equal time and the best at equal
// error among the variants no worse than the original on every scene (a variant that makes some
// scene worse than not filtering is no default), or among all where none is.
std::string recommendation(const std::vector<Summary>& summaries, const Markup& m) {
    if (summaries.empty()) return "";
    std::vector<const Summary*> safe;
    std::vector<std::string> unsafe;
    for (const Summary& s : summaries)
        if (s.noWorse == s.scenes)
            safe.push_back(&s);
        else
            unsafe.push_back(s.method + " (" + std::to_string(s.scenes - s.noWorse) + " of " +
                             std::to_string(s.scenes) + ")");
    const bool anySafe = !safe.empty();
    if (!anySafe)
        for (const Summary& s : summaries) safe.push_back(&s);
    const Summary* atTime =
        *std::max_element(safe.begin(), safe.end(), [](const Summary* a, const Summary* b) {
            return geometricMean(a->errorRatios) < geometricMean(b->errorRatios);
        });
    const Summary* atError =
        *std::max_element(safe.begin(), safe.end(), [](const Summary* a, const Summary* b) {
            return median(a->speedups) < median(b->speedups);
        });
    const double ratio = geometricMean(atTime->errorRatios);
    const double speedup = median(atError->speedups);
    std::string out =
        m.strong("Which set to use.") + " At equal time: " + m.method(atTime->method) +
        (ratio >= 1.0 ? ": supersampling in its time has "
                      : ", the best variant, though "
                        "supersampling in its time has only ") +
        m.text(times(ratio)) + " its error (geometric mean over " + std::to_string(atTime->scenes) +
        (atTime->scenes == 1 ? " scene" : " scenes") +
        "). At equal error: " + m.method(atError->method) +
        (speedup >= 1.0 ? ": supersampling needs "
                        : ", the best variant, though supersampling "
                          "needs only ") +
        m.text(times(speedup)) + " its time for its error (median).";
    if (!anySafe)
        out += " Every variant is worse than the original on some scene; the table says where.";
    else if (!unsafe.empty())
        out += " Not counted, as worse than the original on some scenes: " +
               m.text(join(unsafe, ", ")) + ".";
    return out;
}

// A scene's winners as table cells: at equal time, at equal error, the most accurate, and the
// variants worse than the original.
std::vector<std::string> winnerCells(const SceneResult& scene, const Markup& mk) {
    const SceneWinners w = sceneWinners(scene);
    if (w.equalTime == nullptr) return {"", "", "", ""};
    const MethodResult& t = scene.methods[w.equalTime->method];
    const MethodResult& ss = scene.methods[scene.curve[w.equalTime->equalTime.point]];
    const double ratio = w.equalTime->equalTime.errorRatio;
    const std::string timeCell =
        ratio >= 1.0 ? mk.method(t.method) + ": " + mk.text(ss.method) + " in its time has " +
                           mk.text(times(ratio)) + " its error"
                     : mk.strong("supersampling") + ": " + mk.text(ss.method) + " in " +
                           mk.text(t.method) + "'s time has " + mk.text(times(ratio)) +
                           " the error of " + mk.text(t.method) + ", the best variant";
    const MethodResult& e = scene.methods[w.equalError->method];
    const EqualError& ee = w.equalError->equalError;
    const std::string more = ee.reached ? "" : "> ";
    const std::string errorCell =
        ee.belowCurve       ? mk.strong("the original") + ": no variant is more accurate"
        : ee.speedup >= 1.0 ? mk.method(e.method) + ": " + mk.text(more + times(ee.speedup)) +
                                  " faster than supersampling at its error (" + mk.text(more) +
                                  format("%.1f", ee.spp) + " spp)"
                            : mk.strong("supersampling") + ": " + format("%.1f", ee.spp) +
                                  " spp reach " + mk.text(e.method) + "'s error in " +
                                  mk.text(times(ee.speedup)) + " its time, the best variant's";
    const MethodResult& a = scene.methods[w.accurate->method];
    std::vector<std::string> worse;
    for (const VariantComparison& v : scene.variants) {
        const MethodResult& m = scene.methods[v.method];
        const double r = errorOverOriginal(scene, m);
        if (r > 1.0) worse.push_back(mk.text(m.method + " (" + times(r) + ")"));
    }
    return {timeCell, errorCell, mk.method(a.method) + " (" + format("%.4f", a.rms8) + ")",
            worse.empty() ? "none" : join(worse, ", ")};
}

const std::vector<std::string> kWinnerHeader = {
    "scene", "at equal time", "at equal error", "most accurate (rms_8bit)",
    "worse than the original (its error over the original's)"};

// The top of the page: which set to use, each variant's verdict over the suite (as results.md's
// first table), then per scene, linked to its section, its winners and every variant worse than
// the unfiltered shader.
void htmlSummary(std::ostream& out, const std::vector<SceneResult>& scenes) {
    const Markup mk;
    const std::vector<Summary> summaries = summarize(scenes);
    out << "<section id=\"summary\">\n<h2>Summary</h2>\n<p>" << recommendation(summaries, mk)
        << "</p>\n<table id=\"verdicts\"><tr><th>" << join(kVerdictHeader, "</th><th>")
        << "</th></tr>\n";
    for (const Summary& s : summaries) {
        std::vector<std::string> cells = verdictCells(s);
        for (std::string& c : cells) c = escapeMarkup(c);
        cells[0] = mk.swatch(s.method) + cells[0];
        out << "<tr><td>" << join(cells, "</td><td>") << "</td></tr>\n";
    }
    out << "</table>\n<table id=\"winners\"><tr><th>" << join(kWinnerHeader, "</th><th>")
        << "</th></tr>\n";
    for (const SceneResult& scene : scenes)
        out << "<tr><td><a href=\"#" << sceneAnchor(scene.name) << "\">" << escapeMarkup(scene.name)
            << "</a></td><td>" << join(winnerCells(scene, mk), "</td><td>") << "</td></tr>\n";
    out << "</table>\n</section>\n";
}

// A colour bar for a heat map: the CSS gradient of its colours (the same ramp, in the same sRGB
// values, as the image's), its numbers under it.
std::string colourBar(const std::string& gradient, const std::vector<std::string>& ticks) {
    std::string out =
        "<div class=\"bar\"><div class=\"ramp\" style=\"background:linear-gradient("
        "to right," +
        gradient + ")\"></div><div class=\"ticks\">";
    for (const std::string& t : ticks) out += "<span>" + t + "</span>";
    return out + "</div></div>";
}

// One scene: a row per method of its image, its error's heat map and where its error exceeds the
// original's, then the plot and the table.
void htmlScene(std::ostream& out, const SceneResult& scene, const BenchSettings& settings) {
    const unsigned width = settings.width;
    const unsigned height = settings.height;
    // Images at their own size, or enlarged by a whole factor up to 400 px wide (three to a row
    // on a common screen), each pixel a square block: scaling by any other factor adds a moire
    // of its own to the patterns.
    const unsigned zoom = std::max(1U, 400U / std::max(1U, width));
    const std::string shown = std::to_string(zoom * width);
    auto figure = [&](const std::string& image, const std::string& alt,
                      const std::string& caption) {
        out << "<figure><img src=\"" << escapeMarkup(image) << "\" alt=\"" << escapeMarkup(alt)
            << "\" width=\"" << zoom * width << "\" height=\"" << zoom * height << "\""
            << (zoom > 1 ? " style=\"image-rendering:pixelated\"" : "") << "><figcaption>"
            << caption << "</figcaption></figure>";
    };
    auto note = [&](const std::string& text) { out << "<div class=\"note\">" << text << "</div>"; };
    const std::string scale = format("%g", scene.heatmapScale);
    const std::string half = format("%g", scene.heatmapScale / 2);
    out << "<section class=\"scene\" id=\"" << sceneAnchor(scene.name) << "\">\n<h2>"
        << escapeMarkup(scene.name) << "</h2>\n<p>Every error is rms_8bit against ground truth of "
        << settings.groundTruthSamples << " samples a pixel (its own standard error "
        << format("%.4f", scene.groundTruthError) << "); times are per frame over the original's. "
        << (zoom > 1 ? "Images at " + std::to_string(zoom) +
                           " times their size, each pixel a "
                           "square."
                     : "Images at their own size.")
        << "</p>\n<div class=\"rows\" style=\"--w:" << shown << "px\">\n<div class=\"row head\">"
        << "<div>the image</div><div>its error per pixel"
        << colourBar("#000,#f00 33.33%,#ff0 66.67%,#fff", {"0", half, "&ge; " + scale})
        << "</div><div>its error minus the original's: blue better, red worse"
        << colourBar("#00f,#fff 50%,#f00", {"&le; &minus;" + scale, "0", "&ge; +" + scale})
        << "</div></div>\n";

    out << "<div class=\"row\">";
    figure(scene.groundTruthImage, "ground truth",
           "<b>ground truth</b>: " + std::to_string(settings.groundTruthSamples) +
               " samples a pixel, standard error " + format("%.4f", scene.groundTruthError));
    note("the reference of every error");
    note("");
    out << "</div>\n";

    // The original, supersampling at each variant's equal time (named by the variants it is
    // equal to), the variants.
    std::vector<std::size_t> rows = {scene.curve.front()};
    std::vector<std::size_t> equalTo;
    for (const VariantComparison& v : scene.variants) equalTo.push_back(v.equalTime.point);
    std::sort(equalTo.begin(), equalTo.end());
    equalTo.erase(std::unique(equalTo.begin(), equalTo.end()), equalTo.end());
    for (const std::size_t point : equalTo)
        if (point != 0) rows.push_back(scene.curve[point]);
    for (const VariantComparison& v : scene.variants) rows.push_back(v.method);
    for (const std::size_t i : rows) {
        const MethodResult& m = scene.methods[i];
        const auto v = std::find_if(scene.variants.begin(), scene.variants.end(),
                                    [&](const VariantComparison& c) { return c.method == i; });
        std::string numbers = "rms_8bit error " + format("%.4f", m.rms8) + " &middot; " +
                              escapeMarkup(times(m.timeRatio, "%.1f")) + " the original's time";
        if (m.supersampling() && i != scene.curve.front()) {
            std::vector<std::string> to;
            for (const VariantComparison& c : scene.variants)
                if (scene.curve[c.equalTime.point] == i)
                    to.push_back(escapeMarkup(scene.methods[c.method].method));
            numbers += " &middot; equal time to " + join(to, ", ");
        }
        if (v != scene.variants.end()) {
            const MethodResult& ss = scene.methods[scene.curve[v->equalTime.point]];
            const double over = errorOverOriginal(scene, m);
            numbers += " &middot; " + escapeMarkup(times(over)) + " the original's error";
            if (over > 1.0) numbers += " <strong class=\"worse\">worse than the original</strong>";
            numbers += " &middot; " + escapeMarkup(ss.method) +
                       " in its time: " + escapeMarkup(times(v->equalTime.errorRatio)) +
                       " its error";
            if (!v->equalError.belowCurve)
                numbers += " &middot; supersampling at its error: " +
                           escapeMarkup(equalErrorText(v->equalError)) + " spp, " +
                           escapeMarkup(speedupText(v->equalError)) + " its time";
            if (!m.shader.empty()) numbers += " &middot; hand-written: " + escapeMarkup(m.shader);
        }
        const std::string name = Markup{}.method(m.method);
        out << "<div class=\"row\">";
        figure(m.image, m.method, name + ": " + numbers);
        figure(m.heatmap, m.method + ": error per pixel",
               name + ": its error per pixel, white at " + scale + " and above");
        if (m.changeMap.empty())
            note("the reference of this column");
        else
            figure(m.changeMap, m.method + ": its error minus the original's",
                   name + ": where its error exceeds the original's (red) or is below it (blue)");
        out << "</div>\n";
    }
    out << "</div>\n<figure class=\"plot\">" << errorTimePlot(scene)
        << "</figure>\n<table><tr><th>method</th><th>rms_8bit</th><th>PSNR</th><th>time</th>"
           "<th>compile</th><th>Pareto</th></tr>\n";
    for (const MethodResult& m : scene.methods)
        out << "<tr><td>" << Markup{}.swatch(m.method) << escapeMarkup(m.method) << "</td><td>"
            << format("%.4f", m.rms8) << "</td><td>" << format("%.1f dB", m.psnr) << "</td><td>"
            << format("%.1fx", m.timeRatio) << "</td><td>"
            << format("%.0f ms", m.compileSeconds * 1e3) << "</td><td>" << (m.pareto ? "yes" : "")
            << "</td></tr>\n";
    out << "</table>\n</section>\n";
}

}  // namespace

SceneWinners sceneWinners(const SceneResult& scene) {
    SceneWinners w;
    for (const VariantComparison& v : scene.variants) {
        if (w.equalTime == nullptr || v.equalTime.errorRatio > w.equalTime->equalTime.errorRatio)
            w.equalTime = &v;
        if (w.equalError == nullptr || v.equalError.speedup > w.equalError->equalError.speedup)
            w.equalError = &v;
        if (w.accurate == nullptr ||
            scene.methods[v.method].rms8 < scene.methods[w.accurate->method].rms8)
            w.accurate = &v;
    }
    return w;
}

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
    const std::vector<Summary> summaries = summarize(scenes);
    for (const Summary& s : summaries) out << "| " << join(verdictCells(s), " | ") << " |\n";
    if (!summaries.empty()) {
        const Markup mk{false};
        out << '\n'
            << recommendation(summaries, mk) << "\n\n| " << join(kWinnerHeader, " | ")
            << " |\n|---|---|---|---|---|\n";
        for (const SceneResult& scene : scenes)
            out << "| " << scene.name << " | " << join(winnerCells(scene, mk), " | ") << " |\n";
    }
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
    // The plots beside this file, so that the page shows each scene's trade where Markdown is
    // rendered (the published benchmark keeps them in the repository).
    out << '\n';
    for (const SceneResult& scene : scenes)
        out << "![" << scene.name << ": error against time](" << scene.name << "/plot.svg)\n";
    return out.str();
}

std::string htmlReport(const std::vector<SceneResult>& scenes, const BenchSettings& settings) {
    std::ostringstream out;
    // The rows' columns are as wide as their images (--w): they never wrap, whatever the window.
    out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
           "<title>blc bench</title>\n<style>"
           "body{font-family:sans-serif;margin:2em;color:#222}p,nav{max-width:60em}"
           "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;"
           "padding:2px 8px;text-align:right;vertical-align:top}th{background:#eee}"
           "td:first-child,th:first-child,#winners td,#winners th{text-align:left}"
           "td:first-child{white-space:nowrap}"
           ".swatch{display:inline-block;width:.8em;height:.8em;margin-right:.3em}"
           ".row{display:grid;grid-template-columns:repeat(3,var(--w));column-gap:16px;"
           "width:max-content;margin-bottom:14px}"
           ".row figure{margin:0;width:var(--w)}.row img{display:block}"
           "figcaption,.note,.head{font-size:small}.note{color:#666}"
           ".head{font-weight:bold}.bar{font-weight:normal;margin-top:4px}"
           ".ramp{height:12px;border:1px solid #999}"
           ".ticks{display:flex;justify-content:space-between}"
           ".worse{color:#b00}figure.plot{margin:1em 0}"
           "</style></head><body>\n<h1>blc bench</h1>\n<p>"
        << escapeMarkup(settings.device) << ", " << settings.width << " &times; " << settings.height
        << " pixels, &sigma; = " << settings.sigma << " px; error rms_8bit against "
        << settings.groundTruthSamples
        << "-sample ground truth; times relative to the original in the same run.</p>\n"
        << "<nav id=\"contents\"><b>Contents</b>: <a href=\"#summary\">summary</a>";
    for (const SceneResult& scene : scenes)
        out << " &middot; <a href=\"#" << sceneAnchor(scene.name) << "\">"
            << escapeMarkup(scene.name) << "</a>";
    out << "</nav>\n";
    htmlSummary(out, scenes);
    for (const SceneResult& scene : scenes) htmlScene(out, scene, settings);
    out << "</body></html>\n";
    return out.str();
}

}  // namespace blc::bench
