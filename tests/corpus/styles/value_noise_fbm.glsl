#version 450
// value-noise fbm: sin/fract hash of the lattice, cubic interpolation, 5 octaves with a rotation between them, a clamped cubic ramp to colour

float hash(vec2 q)
{
    return fract(sin(dot(q, vec2(127.1, 311.7))) * 43758.5453123);
}

float noise(vec2 q)
{
    vec2 i = floor(q);
    vec2 f = fract(q);
    vec2 u = f * f * (3.0 - 2.0 * f);
    float a = hash(i);
    float b = hash(i + vec2(1.0, 0.0));
    float c = hash(i + vec2(0.0, 1.0));
    float d = hash(i + vec2(1.0, 1.0));
    return mix(mix(a, b, u.x), mix(c, d, u.x), u.y);
}

float fbm(vec2 q)
{
    const mat2 m = mat2(1.6, 1.2, -1.2, 1.6);
    float f = 0.0;
    float amp = 0.5;
    for (int i = 0; i < 5; i++) {
        f += amp * noise(q);
        q = m * q;
        amp *= 0.5;
    }
    return f;
}

vec3 shade(vec2 p)
{
    float f = fbm(p / 24.0);
    float s = clamp((f - 0.2) / 0.6, 0.0, 1.0);
    s = s * s * (3.0 - 2.0 * s);
    return mix(vec3(0.1, 0.2, 0.4), vec3(0.95, 0.9, 0.8), s);
}
