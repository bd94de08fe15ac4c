#version 450
// Benchmark scene (shaders/README.md): ground plane, color circles (RGB), parallax ripples.
#define PARALLAX_RIPPLES
#include "plane/parallax.glsl"
#include "plane/pattern_color_circles.glsl"

vec3 shade(vec2 p) { return colorCircles(planeSurface(p)); }
