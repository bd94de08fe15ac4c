// What the bench's SVG plots and its HTML page share: the palette their methods' colours come
// from, how numbers are written, and how text is escaped.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace blc::bench {

// Supersampling's colour; no method takes it.
inline constexpr const char* kSupersamplingColour = "#1f77b4";

// Distinct on white and from supersampling's blue: the colours of the known rule sets
// (methodColour), then those of every other name, chosen by a hash, so that a user's own variant
// never takes the colour of a rule set it is compared with.
inline const char* const kMethodColours[] = {"#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
                                             "#e377c2", "#17becf", "#bcbd22", "#7f7f7f", "#393b79",
                                             "#637939", "#843c39", "#c49c94"};
inline const char* const kOtherColours[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a",
                                            "#66a61e", "#e6ab02", "#a6761d", "#666666"};

// A number for an SVG attribute or label, with `digits` significant digits (%g).
inline std::string svgNumber(double v, int digits) {
    char text[32];
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    return text;
}

// Text for an element or an attribute value of SVG or HTML.
inline std::string escapeMarkup(std::string_view text) {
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

}  // namespace blc::bench
