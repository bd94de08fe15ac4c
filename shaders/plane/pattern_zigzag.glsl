// Base pattern 5, zigzag (RGB): stripes along a sine-displaced coordinate, lit with a specular
// term whose reflection uses the unclamped L . N_s (shaders/README.md, "Base patterns").
#ifndef PLANE_PATTERN_ZIGZAG_GLSL
#define PLANE_PATTERN_ZIGZAG_GLSL

#include "lighting.glsl"

vec3 zigzag(PlaneSample s) {
    float sz = s.uv.x + 0.8 * sin(s.uv.y);  // s = u + 0.8 sin v
    float m = 1.0 - step(sin(sz), 0.0);  // m = [sin s > 0]
    float k = 0.5 + 0.5 * cos(sz / 2.0);
    vec3 c1 = vec3(1.0, 1.0, 1.0);
    vec3 c2 = vec3(0.3, 0.3, 1.0);
    vec3 stripes = m * (c1 + (c2 - c1) * k);  // "mix" in shaders/README.md
    float nDotL = lightDot(s);
    float d = max(nDotL, 0.0);
    float spec = lightSpecular(s, nDotL, 50.0);  // S, with R = 2 (L . N_s) N_s - L
    return 0.8 * d * stripes + spec + 0.1;
}

#endif
