#version 450
// a loop whose condition is the counter's test 'and' an 'or' of two others, each of its own
// short circuit: it stops at its bound or where both others fail
vec3 shade(vec2 p)
{
    float s = 0.0;
    for (int i = 0; i < 5 && (s < 1.2 || p.x > 0.7 * p.y); ++i)
        s += 0.35 + 0.25 * sin(p.x * 0.21 + p.y * 0.13 + float(i));
    return vec3(s * 0.3, fract(s), 0.5);
}
