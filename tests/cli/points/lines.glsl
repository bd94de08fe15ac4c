#version 450
#include "lines_lib.glsl"

vec3 shade(vec3 p) {
    float a = exp(-(p.x * p.x));
    float b = exp(-(p.y * p.y));
    return vec3(a, b, bump(p.z));
}
// exp(-x^2) of three components of equal moments (lines.txt), on three lines of two files: a on
// line 5 here, b on line 6, c on line 5 of lines_lib.glsl. Each result tells which rule set its
// line took.
