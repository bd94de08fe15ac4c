#version 450
// Benchmark scene (shaders/README.md): ground plane, checkerboard (greyscale), parallax ripples.
#define PARALLAX_RIPPLES
#include "plane/parallax.glsl"
#include "plane/pattern_checkerboard.glsl"

float shade(vec2 p) { return checkerboard(planeSurface(p)); }
