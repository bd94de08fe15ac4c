#version 450
// flower petals in polar form: r against 0.3 + 0.15 cos(7a), two layers, an outline and a centre

const vec2 RES = vec2(240.0, 160.0);

vec3 shade(vec2 p)
{
    vec2 q = (p - 0.5 * RES) / RES.y;
    float r = length(q);
    float a = atan(q.y, q.x);
    float outer = 0.32 + 0.12 * cos(7.0 * a);
    float inner = 0.18 + 0.06 * cos(7.0 * a + 1.57);
    vec3 col = vec3(0.15, 0.35, 0.15);
    col = mix(col, vec3(0.9, 0.3, 0.5), smoothstep(0.0, 0.01, outer - r));
    col = mix(col, vec3(1.0, 0.7, 0.8), smoothstep(0.0, 0.01, inner - r));
    float edge = abs(r - outer);
    col *= smoothstep(0.0, 0.008, edge);
    col = mix(col, vec3(1.0, 0.85, 0.2), step(r, 0.05));
    return col;
}
