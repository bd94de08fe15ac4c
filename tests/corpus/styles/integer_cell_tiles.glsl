#version 450
// random tiles by an integer cell hash without bit operations: ivec2 from floor, multiply-add and %, a jittered dot per cell and a colour per bucket

int cellHash(ivec2 c)
{
    int h = (c.x * 1103 + c.y * 2731 + 17) % 1024;
    return (h * 37 + c.x * 5) % 97;
}

vec3 shade(vec2 p)
{
    vec2 q = p / 6.0;
    ivec2 c = ivec2(floor(q));
    vec2 f = fract(q) - 0.5;
    int h = cellHash(c);
    float jitter = float(h % 10) / 10.0 - 0.45;
    float r = 0.2 + 0.2 * float(h % 3) / 2.0;
    float d = length(f - vec2(jitter * 0.5, 0.0));
    float dotMask = smoothstep(-0.05, 0.05, r - d);
    vec3 base = h < 32 ? vec3(0.9, 0.4, 0.2) : (h < 64 ? vec3(0.2, 0.6, 0.9) : vec3(0.9, 0.9, 0.3));
    vec3 bg = ((c.x + c.y) % 2 == 0) ? vec3(0.12) : vec3(0.18);
    return mix(bg, base, dotMask);
}
