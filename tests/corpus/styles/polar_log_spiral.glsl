#version 450
// polar spiral: fract of the angle plus log of the radius gives a 5-armed logarithmic spiral, striped by step

const vec2 RES = vec2(240.0, 160.0);
const float TAU = 6.28318531;

vec3 shade(vec2 p)
{
    vec2 q = (p - 0.5 * RES) / RES.y;
    float r = length(q) + 1e-4;
    float a = atan(q.y, q.x) / TAU;
    float s = fract(5.0 * a + 3.0 * log(r));
    float band = step(0.5, s);
    vec3 col = mix(vec3(0.1, 0.1, 0.3), vec3(0.9, 0.4, 0.6), band);
    return col * smoothstep(0.0, 0.05, r);
}
