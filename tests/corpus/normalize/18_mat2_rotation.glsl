#version 450
// mat2 rotation times vector, built by a helper, applied twice

mat2 rot(float a)
{
    float c = cos(a);
    float s = sin(a);
    return mat2(c, s, -s, c);
}

float shade(vec2 p)
{
    vec2 q = rot(0.6) * (p - 0.5);
    q = q * rot(-0.25);
    vec2 g = abs(fract(q * 5.0) - 0.5);
    return smoothstep(0.05, 0.0, min(g.x, g.y));
}
