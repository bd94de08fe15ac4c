// Parallax modes of the ground-plane scenes (shaders/README.md, "Parallax modes"). The scene file
// selects one by defining exactly one of PARALLAX_NONE, PARALLAX_BUMPS, PARALLAX_RIPPLES before
// including this file. HEIGHT_SCALE is H: 1 as in Yang & Barnes 2018 (the default), 3 as in
// Li et al. 2020 (-DHEIGHT_SCALE=3.0).
#ifndef PLANE_PARALLAX_GLSL
#define PLANE_PARALLAX_GLSL

#include "camera.glsl"

#ifndef HEIGHT_SCALE
#define HEIGHT_SCALE 1.0
#endif

#if defined(PARALLAX_NONE) && !defined(PARALLAX_BUMPS) && !defined(PARALLAX_RIPPLES)
#elif !defined(PARALLAX_NONE) && defined(PARALLAX_BUMPS) && !defined(PARALLAX_RIPPLES)
#elif !defined(PARALLAX_NONE) && !defined(PARALLAX_BUMPS) && defined(PARALLAX_RIPPLES)
#else
#error "define exactly one of PARALLAX_NONE, PARALLAX_BUMPS, PARALLAX_RIPPLES"
#endif

const float kHeightScale = float(HEIGHT_SCALE);  // H

#if !defined(PARALLAX_NONE)
// The height field h and its partial derivatives (h_u, h_v) at (u, v).
struct PlaneHeight {
    float h;
    vec2 slope;  // (h_u, h_v)
};

PlaneHeight planeHeight(vec2 uv) {
    float u = uv.x;
    float v = uv.y;
    PlaneHeight height;
#if defined(PARALLAX_BUMPS)
    height.h = kHeightScale * sin(u) * sin(v);
    height.slope = vec2(kHeightScale * cos(u) * sin(v), kHeightScale * sin(u) * cos(v));
#else  // PARALLAX_RIPPLES
    float rho = sqrt(u * u + v * v);
    height.h = kHeightScale / 3.0 * sin(3.0 * rho);
    height.slope = vec2(kHeightScale * (u / rho) * cos(3.0 * rho),
                        kHeightScale * (v / rho) * cos(3.0 * rho));
#endif
    return height;
}
#endif

// Applies the selected mode: (u', v') = (u, v) + h * (V.x, V.y) (no division by V.z) and
// N_s = n' / |n'| with n' = (h_u, h_v, 1) (the published sign). Mode none leaves s as it is.
PlaneSample planeParallax(PlaneSample s) {
#if !defined(PARALLAX_NONE)
    PlaneHeight height = planeHeight(s.uv);
    vec3 n = vec3(height.slope.x, height.slope.y, 1.0);
    s.normal = normalize(n);
    s.uv = vec2(s.uv.x + height.h * s.view.x, s.uv.y + height.h * s.view.y);
#endif
    return s;
}

// The camera, then the parallax: what every pattern starts from.
PlaneSample planeSurface(vec2 p) { return planeParallax(planeCamera(p)); }

#endif
