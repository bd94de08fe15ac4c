#version 450
// Includes a file with an error: the diagnostic must name the included file and its line, and a
// note the line here that includes it.
#include "broken.glsl"

float shade(vec2 p) { return broken(p.x); }
