#version 450
// early return inside an if in a helper function

float sdBox(vec2 q, vec2 b)
{
    vec2 d = abs(q) - b;
    if (max(d.x, d.y) < 0.0) {
        return max(d.x, d.y);
    }
    return length(max(d, vec2(0.0)));
}

float shade(vec2 p)
{
    float d = sdBox(p - vec2(0.5), vec2(0.25, 0.15));
    return 1.0 - smoothstep(0.0, 0.02, d);
}
