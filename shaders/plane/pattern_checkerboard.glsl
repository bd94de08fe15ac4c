// Base pattern 1, checkerboard (greyscale), lit (shaders/README.md, "Base patterns").
#ifndef PLANE_PATTERN_CHECKERBOARD_GLSL
#define PLANE_PATTERN_CHECKERBOARD_GLSL

#include "lighting.glsl"

float checkerboard(PlaneSample s) {
    float sq = step(0.5, fract(s.uv.x / 20.0));  // s = [fract(u/20) >= 1/2]
    float q = step(0.5, fract(s.uv.y / 20.0));   // q = [fract(v/20) >= 1/2]
    float pattern = sq * q + (1.0 - sq) * (1.0 - q);
    float ln = lightLambert(s);
    return ln * pattern + lightSpecular(s, ln, 50.0);
}

#endif
