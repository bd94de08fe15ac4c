// Base pattern 3, color circles (RGB): the circles lattice with a per-cell radius and a colour
// that varies over the plane, lit with a specular term (shaders/README.md, "Base patterns").
#ifndef PLANE_PATTERN_COLOR_CIRCLES_GLSL
#define PLANE_PATTERN_COLOR_CIRCLES_GLSL

#include "lighting.glsl"
#include "pattern_circles.glsl"

vec3 colorCircles(PlaneSample s) {
    float u = s.uv.x;
    float v = s.uv.y;
    float i = floor(u / kCircleSpacing);
    float j = floor(v / kCircleSpacing);
    float radius = (0.8 + 0.1 * sin(i + j) + 0.1 * cos(i - j)) * kCircleRadius;  // R_ij
    float disk = circleDisk(circleDistance(s.uv), radius);
    vec3 color = vec3(0.6 + 0.4 * sin(u / 10.0), 0.0, 0.5 + 0.5 * cos(v / 10.0));
    float ln = lightLambert(s);
    return color * ln * disk + lightLit(s) * lightSpecular(s, ln, 25.0);
}

#endif
