// The camera shared by the ground-plane scenes (shaders/README.md, "Camera"): a pixel position
// becomes the hit point on the plane z = 0, its texture coordinates and the view vector.
#ifndef PLANE_CAMERA_GLSL
#define PLANE_CAMERA_GLSL

const float kImageWidth = 480.0;         // W
const vec3 kEye = vec3(0.0, 0.0, 50.0);  // O

// One shading point on the plane. `uv` and `normal` start as (P.x, P.y) and N; the parallax
// step replaces them by (u', v') and N_s.
struct PlaneSample {
    vec2 uv;      // texture coordinates
    vec3 normal;  // shading normal, unit
    vec3 view;    // V = -r, unit, surface -> eye
};

// p is the pixel position in pixels: p = (x + 0.5, y + 0.5), row 0 at the top.
PlaneSample planeCamera(vec2 p) {
    float halfWidth = 0.5 * kImageWidth;
    vec3 d = vec3(p.x - 0.5 - halfWidth, p.y - 0.5 + 1.0, halfWidth);
    vec3 r = normalize(vec3(-d.x, -d.z, -d.y));
    vec3 hit = kEye + r * (-50.0 / r.z);
    PlaneSample s;
    s.uv = hit.xy;
    s.normal = vec3(0.0, 0.0, 1.0);
    s.view = -r;
    return s;
}

#endif
