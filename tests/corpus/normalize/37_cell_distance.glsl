#version 450
// a cell's distance from its centre as dot, length and normalize of a vector fract

vec3 shade(vec2 p)
{
    vec2 q = (fract(p * 0.37) - 0.5) * 1.5 + 0.05;
    float d2 = dot(q, q);
    float d = length(vec3(q, 0.2));
    vec2 n = normalize(q + vec2(0.01, 0.0));
    return vec3(d2, d, 0.5 + 0.5 * n.x);
}
