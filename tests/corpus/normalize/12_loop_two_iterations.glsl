#version 450
// constant for loop with 2 iterations, counter used in the body

vec2 shade(vec2 p)
{
    vec2 q = p;
    for (int i = 0; i < 2; i++) {
        float s = float(i + 1);
        q = abs(q * 2.0 - 1.0) * 0.5 + vec2(0.1 * s, -0.05 * s);
    }
    return q;
}
