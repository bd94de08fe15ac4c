// Base pattern 2, circles (greyscale), lit; also the circle lattice that color circles reuses
// (shaders/README.md, "Base patterns").
#ifndef PLANE_PATTERN_CIRCLES_GLSL
#define PLANE_PATTERN_CIRCLES_GLSL

#include "lighting.glsl"

const float kCircleSpacing = 20.0;       // D
const float kCircleRadius = 25.0 / 3.0;  // r_c
const float kCircleGap = 5.0 / 3.0;      // g

// Distance rho from (u, v) to the centre of its lattice cell's circle.
float circleDistance(vec2 uv) {
    float xm = fract(uv.x / kCircleSpacing) * kCircleSpacing - kCircleGap;
    float ym = fract(uv.y / kCircleSpacing) * kCircleSpacing - kCircleGap;
    float dx = xm - kCircleRadius;
    float dy = ym - kCircleRadius;
    return sqrt(dx * dx + dy * dy);
}

// 1 inside a disk of the given radius, 0 outside.
float circleDisk(float rho, float radius) { return 0.5 - 0.5 * sign(rho - radius); }

float circles(PlaneSample s) {
    float disk = circleDisk(circleDistance(s.uv), kCircleRadius);
    return lightLambert(s) * disk;
}

#endif
