#version 450
// Benchmark scene (shaders/README.md): ground plane, circles (greyscale), parallax ripples.
#define PARALLAX_RIPPLES
#include "plane/parallax.glsl"
#include "plane/pattern_circles.glsl"

float shade(vec2 p) { return circles(planeSurface(p)); }
