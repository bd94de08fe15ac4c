#version 450
// Benchmark scene (shaders/README.md): ground plane, color circles (RGB), parallax none.
#define PARALLAX_NONE
#include "plane/parallax.glsl"
#include "plane/pattern_color_circles.glsl"

vec3 shade(vec2 p) { return colorCircles(planeSurface(p)); }
