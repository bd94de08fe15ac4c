#version 450
// 64-iteration constant loop: fixed-step escape-time style accumulation

float shade(vec2 p)
{
    vec2 c = p * 2.5 - vec2(1.75, 1.25);
    vec2 z = vec2(0.0);
    float inside = 0.0;
    for (int i = 0; i < 64; ++i) {
        z = vec2(z.x * z.x - z.y * z.y, 2.0 * z.x * z.y) + c;
        z = clamp(z, vec2(-4.0), vec2(4.0));
        inside += step(dot(z, z), 4.0);
    }
    return inside / 64.0;
}
