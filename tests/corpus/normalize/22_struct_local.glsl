#version 450
// struct type used as locals, passed to and returned from helpers

struct Hit {
    float dist;
    vec3 color;
};

Hit circleHit(vec2 q, vec2 c, float r, vec3 col)
{
    Hit h;
    h.dist = length(q - c) - r;
    h.color = col;
    return h;
}

Hit closer(Hit a, Hit b)
{
    return a.dist < b.dist ? a : b;
}

vec3 shade(vec2 p)
{
    Hit a = circleHit(p, vec2(0.35, 0.5), 0.2, vec3(1.0, 0.3, 0.2));
    Hit b = circleHit(p, vec2(0.65, 0.5), 0.25, vec3(0.2, 0.6, 1.0));
    Hit h = closer(a, b);
    float mask = 1.0 - smoothstep(0.0, 0.01, h.dist);
    return h.color * mask + vec3(0.1) * (1.0 - mask);
}
