#version 450
// one helper function called twice from shade

float hash(vec2 q)
{
    return fract(sin(dot(q, vec2(127.1, 311.7))) * 43758.5453);
}

float shade(vec2 p)
{
    vec2 cell = floor(p * 8.0);
    float a = hash(cell);
    float b = hash(cell + vec2(1.0, 0.0));
    return mix(a, b, smoothstep(0.0, 1.0, fract(p.x * 8.0)));
}
