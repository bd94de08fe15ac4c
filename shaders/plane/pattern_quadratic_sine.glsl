// Base pattern 4, quadratic sine (RGB): bands of a sine plus a quadratic form, lit with a
// specular term (shaders/README.md, "Base patterns").
#ifndef PLANE_PATTERN_QUADRATIC_SINE_GLSL
#define PLANE_PATTERN_QUADRATIC_SINE_GLSL

#include "lighting.glsl"

vec3 quadraticSine(PlaneSample s) {
    float x = s.uv.x;
    float y = s.uv.y + 55.0;
    float a = 3.01;
    float b = 0.01;
    float c = 0.01;
    float w = fract(0.2 * sin(x + y) + 0.003 * (a * x * x + b * y * y + c * x * y));
    vec3 color = w * vec3(1.0, 1.0, 1.0) + (1.0 - w) * vec3(0.0, 0.0, 1.0);
    float ln = lightLambert(s);
    return color * ln + lightLit(s) * lightSpecular(s, ln, 25.0);
}

#endif
