#version 450
// Benchmark scene (shaders/README.md): ground plane, checkerboard (greyscale), parallax none.
#define PARALLAX_NONE
#include "plane/parallax.glsl"
#include "plane/pattern_checkerboard.glsl"

float shade(vec2 p) { return checkerboard(planeSurface(p)); }
