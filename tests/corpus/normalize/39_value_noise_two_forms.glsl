#version 450
// value noise two ways, each a function of a cell and its fraction: corner hashes by mix, and
// the same as a polynomial in the cubic ramps; an octave of each summed

float hash(vec2 q)
{
    return fract(sin(dot(q, vec2(127.1, 311.7))) * 43758.5453);
}

float mixedNoise(vec2 q)
{
    vec2 i = floor(q);
    vec2 f = fract(q);
    vec2 u = f * f * (3.0 - 2.0 * f);
    return mix(mix(hash(i), hash(i + vec2(1.0, 0.0)), u.x),
               mix(hash(i + vec2(0.0, 1.0)), hash(i + vec2(1.0, 1.0)), u.x), u.y);
}

float polynomialNoise(vec2 q)
{
    vec2 i = floor(q);
    vec2 f = q - i;
    vec2 u = f * f * (3.0 - 2.0 * f);
    float a = hash(i);
    float b = hash(i + vec2(1.0, 0.0));
    float c = hash(i + vec2(0.0, 1.0));
    float d = hash(i + vec2(1.0, 1.0));
    return a + (b - a) * u.x + (c - a) * u.y + (a - b - c + d) * u.x * u.y;
}

vec3 shade(vec2 p)
{
    float n = mixedNoise(p / 5.0) + polynomialNoise(p / 2.5 + vec2(3.1, 7.7));
    return mix(vec3(0.15, 0.2, 0.35), vec3(0.9, 0.85, 0.7), 0.5 * n);
}
