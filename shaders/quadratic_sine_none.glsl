#version 450
// Benchmark scene (shaders/README.md): ground plane, quadratic sine (RGB), parallax none.
#define PARALLAX_NONE
#include "plane/parallax.glsl"
#include "plane/pattern_quadratic_sine.glsl"

vec3 shade(vec2 p) { return quadraticSine(planeSurface(p)); }
