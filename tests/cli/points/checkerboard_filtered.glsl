#version 450
// A hand-written band-limited checkerboard for the flat scene, as a user would write one to
// compare with blc's variants (blc bench --methods ...,checkerboard_filtered.glsl measures it as
// it is): each square wave is averaged over a box as wide as the pixel's footprint on the plane,
// which differences of the surface position one pixel apart estimate; the lighting is taken at
// the pixel's centre.
#define PARALLAX_NONE
#include "../../../shaders/plane/parallax.glsl"
#include "../../../shaders/plane/lighting.glsl"

// The integral of step(0.5, fract(t)) from 0 to x.
float squareIntegral(float x) { return 0.5 * floor(x) + max(fract(x) - 0.5, 0.0); }

// The mean of step(0.5, fract(t)) for t in [x - w/2, x + w/2].
float boxStep(float x, float w) {
    float width = max(w, 1e-4);
    return (squareIntegral(x + 0.5 * width) - squareIntegral(x - 0.5 * width)) / width;
}

float shade(vec2 p) {
    PlaneSample s = planeSurface(p);
    vec2 dx = planeSurface(p + vec2(1.0, 0.0)).uv - s.uv;
    vec2 dy = planeSurface(p + vec2(0.0, 1.0)).uv - s.uv;
    // A box of width sqrt(12) sigma has the variance of the Gaussian pixel filter (sigma 0.5 px).
    vec2 w = 1.73 * (abs(dx) + abs(dy)) / 20.0;
    float sq = boxStep(s.uv.x / 20.0, w.x);
    float q = boxStep(s.uv.y / 20.0, w.y);
    float pattern = sq * q + (1.0 - sq) * (1.0 - q);
    float ln = lightLambert(s);
    return ln * pattern + lightSpecular(s, ln, 50.0);
}
