#version 450
// zone plate: cos of the squared distance from a corner, its frequency rising to past the pixel rate

float shade(vec2 p)
{
    vec2 q = p - vec2(20.0, 20.0);
    return 0.5 + 0.5 * cos(dot(q, q) * 0.01);
}
