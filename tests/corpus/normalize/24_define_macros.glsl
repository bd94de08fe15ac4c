#version 450
// #define object-like and function-like macros used in expressions

#define PI 3.14159265
#define TAU (2.0 * PI)
#define SAT(x) clamp((x), 0.0, 1.0)
#define STRIPES 7.0

float shade(vec2 p)
{
    float a = atan(p.y - 0.5, p.x - 0.5) / TAU + 0.5;
    float s = sin(a * TAU * STRIPES);
    return SAT(s * 2.0 + 0.5) * SAT(1.0 - length(p - 0.5) * 2.0);
}
