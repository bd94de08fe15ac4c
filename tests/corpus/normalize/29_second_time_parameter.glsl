#version 450
// second float parameter (time) driving an animated wave pattern

vec3 shade(vec2 p, float t)
{
    float w = sin(p.x * 10.0 + t * 2.0) * 0.5 + 0.5;
    float v = cos(p.y * 8.0 - t * 1.3) * 0.5 + 0.5;
    float m = w * v;
    vec3 col = vec3(m, 0.5 * (w + v) * 0.6, 1.0 - m);
    if (t > 10.0) {
        col = col.bgr;
    } else {
        col *= 0.5 + 0.05 * t;
    }
    return col;
}
