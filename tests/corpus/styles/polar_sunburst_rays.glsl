#version 450
// polar sunburst: 24 rays by atan of the offset from the centre, a soft disc and a radial falloff

const vec2 RES = vec2(240.0, 160.0);
const float PI = 3.14159265;

vec3 shade(vec2 p)
{
    vec2 q = (p - 0.5 * RES) / RES.y;
    float a = atan(q.y, q.x);
    float r = length(q);
    float rays = smoothstep(-0.1, 0.1, sin(a * 24.0));
    vec3 col = mix(vec3(1.0, 0.55, 0.1), vec3(1.0, 0.85, 0.3), rays);
    col *= 1.0 - 0.6 * smoothstep(0.1, 0.9, r);
    float disc = 1.0 - smoothstep(0.12, 0.13, r);
    return mix(col, vec3(1.0, 0.95, 0.7), disc);
}
