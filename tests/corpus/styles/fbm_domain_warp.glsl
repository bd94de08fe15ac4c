#version 450
// domain-warped fbm: a 3-octave fbm of p displaced by two value noises of p, a sine-free fract hash, smoothstep fade

float hash(vec2 q)
{
    q = fract(q * vec2(0.1031, 0.1030));
    q += dot(q, q.yx + 33.33);
    return fract((q.x + q.y) * q.x);
}

float noise(vec2 q)
{
    vec2 i = floor(q);
    vec2 f = fract(q);
    vec2 u = smoothstep(0.0, 1.0, f);
    return mix(mix(hash(i), hash(i + vec2(1.0, 0.0)), u.x),
               mix(hash(i + vec2(0.0, 1.0)), hash(i + vec2(1.0, 1.0)), u.x), u.y);
}

float fbm(vec2 q)
{
    float s = 0.0;
    float a = 0.5;
    for (int i = 0; i < 3; ++i) {
        s += a * noise(q);
        q = q * 2.02 + vec2(3.1, 1.7);
        a *= 0.5;
    }
    return s / 0.875;
}

vec3 shade(vec2 p)
{
    vec2 q = p / 20.0;
    vec2 w = vec2(noise(q), noise(q + vec2(5.2, 1.3)));
    float f = fbm(q + 2.0 * w);
    vec3 col = mix(vec3(0.1, 0.3, 0.4), vec3(0.9, 0.7, 0.4), f);
    col = mix(col, vec3(0.2, 0.05, 0.1), w.x * w.x);
    return col;
}
