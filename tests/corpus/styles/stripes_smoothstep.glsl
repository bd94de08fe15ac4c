#version 450
// diagonal stripes with smoothstep edges, the period shrinking across the image from 8 to 2 pixels

vec3 shade(vec2 p)
{
    float period = mix(8.0, 2.0, p.x / 240.0);
    float s = fract((p.x + p.y) / period);
    float stripe = smoothstep(0.4, 0.45, s) - smoothstep(0.9, 0.95, s);
    return mix(vec3(0.95), vec3(0.8, 0.1, 0.1), stripe);
}
