#version 450
// inout and out parameters in helper functions (shade keeps plain inputs)

void accumulate(inout vec3 acc, inout float weight, vec3 c, float w)
{
    acc += c * w;
    weight += w;
}

void polar(vec2 q, out float r, out float a)
{
    r = length(q);
    a = atan(q.y, q.x);
}

vec3 shade(vec2 p)
{
    float r;
    float a;
    polar(p - 0.5, r, a);
    vec3 acc = vec3(0.0);
    float wsum = 0.0;
    accumulate(acc, wsum, vec3(1.0, 0.5, 0.2), exp(-r * 4.0));
    accumulate(acc, wsum, vec3(0.2, 0.4, 1.0), 0.5 + 0.5 * sin(a * 6.0));
    accumulate(acc, wsum, vec3(0.1), 0.1);
    return acc / wsum;
}
