#version 450
// Benchmark scene (shaders/README.md): ground plane, zigzag (RGB), parallax ripples.
#define PARALLAX_RIPPLES
#include "plane/parallax.glsl"
#include "plane/pattern_zigzag.glsl"

vec3 shade(vec2 p) { return zigzag(planeSurface(p)); }
