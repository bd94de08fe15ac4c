#version 450
// kaleidoscopic fold: 6 passes of abs-fold, rotation and scaling, then a glow by the distance to an axis

const vec2 RES = vec2(240.0, 160.0);

mat2 rot(float a)
{
    float c = cos(a);
    float s = sin(a);
    return mat2(c, s, -s, c);
}

vec3 shade(vec2 p)
{
    vec2 q = (2.0 * p - RES) / RES.y;
    float scale = 1.0;
    mat2 r = rot(0.7);
    for (int i = 0; i < 6; i++) {
        q = abs(q) - vec2(0.5, 0.3);
        q = r * q;
        q *= 1.4;
        scale *= 1.4;
    }
    float d = abs(q.y) / scale;
    float glow = 0.004 / (d + 0.004);
    return vec3(0.3, 0.6, 1.0) * glow + vec3(0.9, 0.5, 0.2) * smoothstep(0.02, 0.0, length(q) / scale);
}
