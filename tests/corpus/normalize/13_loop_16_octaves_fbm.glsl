#version 450
// 16-iteration constant loop: fbm octaves with a helper call in the body

const int OCTAVES = 16;

float hash(vec2 q)
{
    return fract(sin(dot(q, vec2(41.3, 289.1))) * 45758.5453);
}

float valueNoise(vec2 q)
{
    vec2 i = floor(q);
    vec2 f = fract(q);
    f = f * f * (3.0 - 2.0 * f);
    return mix(mix(hash(i), hash(i + vec2(1.0, 0.0)), f.x),
               mix(hash(i + vec2(0.0, 1.0)), hash(i + vec2(1.0)), f.x), f.y);
}

float shade(vec2 p)
{
    float sum = 0.0;
    float amp = 0.5;
    vec2 q = p * 2.0;
    for (int i = 0; i < OCTAVES; ++i) {
        sum += amp * valueNoise(q);
        q = q * 2.03 + vec2(1.7, 9.2);
        amp *= 0.5;
    }
    return sum;
}
