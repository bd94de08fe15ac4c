// What the bench's SVG plots share: the colours of their curves and how numbers are written.
#pragma once

#include <cstdio>
#include <string>

namespace blc::bench {

inline const char* const kCurveColours[] = {"#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

// A number for an SVG attribute or label, with `digits` significant digits (%g).
inline std::string svgNumber(double v, int digits) {
    char text[32];
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    return text;
}

}  // namespace blc::bench
