// Lighting terms of the ground-plane scenes (shaders/README.md, "Lighting terms"): one directional
// light L, Lambert LN = max(L . N_s, 0) and Phong Spec_k = max(R . V, 0)^k.
#ifndef PLANE_LIGHTING_GLSL
#define PLANE_LIGHTING_GLSL

#include "camera.glsl"

const vec3 kLight = normalize(vec3(0.3, 0.8, 1.0));  // L

// L . N_s, unclamped.
float lightDot(PlaneSample s) { return dot(kLight, s.normal); }

// LN = max(L . N_s, 0).
float lightLambert(PlaneSample s) { return max(lightDot(s), 0.0); }

// [LN > 0], i.e. [L . N_s > 0], as a step.
float lightLit(PlaneSample s) { return 1.0 - step(lightDot(s), 0.0); }

// max(R . V, 0)^k with R = 2 * nDotL * N_s - L. The scenes pass nDotL = LN; zigzag passes the
// unclamped L . N_s.
float lightSpecular(PlaneSample s, float nDotL, float k) {
    vec3 reflected = 2.0 * nDotL * s.normal - kLight;
    return pow(max(dot(reflected, s.view), 0.0), k);
}

#endif
