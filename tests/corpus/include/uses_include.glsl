#version 450
// Pulls its pattern from an include directory given with -I.
#include "stripes.glsl"

vec3 shade(vec2 p) { return vec3(stripes(p.x), stripes(p.y), 0.5); }
