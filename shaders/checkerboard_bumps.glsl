#version 450
// Benchmark scene (shaders/README.md): ground plane, checkerboard (greyscale), parallax bumps.
#define PARALLAX_BUMPS
#include "plane/parallax.glsl"
#include "plane/pattern_checkerboard.glsl"

float shade(vec2 p) { return checkerboard(planeSurface(p)); }
