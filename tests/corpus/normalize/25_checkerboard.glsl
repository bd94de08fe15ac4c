#version 450
// checkerboard procedural pattern via fract/step

vec3 shade(vec2 p)
{
    vec2 f = fract(p * 8.0);
    vec2 s = step(0.5, f);
    float checker = abs(s.x - s.y);
    return mix(vec3(0.15), vec3(0.9), checker);
}
