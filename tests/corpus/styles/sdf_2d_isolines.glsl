#version 450
// 2D signed distance shapes (circle, box, segment) joined by smooth-min, shown with inside/outside colours and isolines

const vec2 RES = vec2(240.0, 160.0);

float sdBox(vec2 q, vec2 b)
{
    vec2 d = abs(q) - b;
    return length(max(d, 0.0)) + min(max(d.x, d.y), 0.0);
}

float sdSegment(vec2 q, vec2 a, vec2 b)
{
    vec2 pa = q - a;
    vec2 ba = b - a;
    float h = clamp(dot(pa, ba) / dot(ba, ba), 0.0, 1.0);
    return length(pa - ba * h);
}

float smin(float a, float b, float k)
{
    float h = max(k - abs(a - b), 0.0) / k;
    return min(a, b) - h * h * k * 0.25;
}

vec3 shade(vec2 p)
{
    vec2 q = (2.0 * p - RES) / RES.y;
    float d = length(q - vec2(-0.6, 0.1)) - 0.35;
    d = smin(d, sdBox(q - vec2(0.4, -0.2), vec2(0.3, 0.2)), 0.3);
    d = smin(d, sdSegment(q, vec2(-0.9, -0.6), vec2(0.9, 0.6)) - 0.04, 0.2);
    vec3 col = d > 0.0 ? vec3(0.9, 0.6, 0.3) : vec3(0.65, 0.85, 1.0);
    col *= 1.0 - exp(-6.0 * abs(d));
    col *= 0.8 + 0.2 * cos(150.0 * d);
    col = mix(col, vec3(1.0), 1.0 - smoothstep(0.0, 0.01, abs(d)));
    return col;
}
