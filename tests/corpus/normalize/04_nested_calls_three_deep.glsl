#version 450
// nested helper calls three levels deep (shade -> fbmLayer -> noise -> hash)

float hash(vec2 q)
{
    return fract(sin(dot(q, vec2(12.9898, 78.233))) * 43758.5453);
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

float fbmLayer(vec2 q, float scale)
{
    return noise(q * scale) / scale;
}

float shade(vec2 p)
{
    return fbmLayer(p, 2.0) + fbmLayer(p + 3.1, 4.0) + fbmLayer(p - 1.7, 8.0);
}
