#version 450
// early returns inside ifs in shade itself, plus a fall-through return

vec4 shade(vec2 p)
{
    if (p.x < 0.0 || p.y < 0.0) {
        return vec4(0.0, 0.0, 0.0, 1.0);
    }
    float r = length(p);
    if (r > 1.0) {
        float fade = exp(1.0 - r);
        return vec4(vec3(0.2, 0.3, 0.4) * fade, 1.0);
    }
    vec3 col = mix(vec3(1.0, 0.9, 0.7), vec3(0.8, 0.3, 0.1), r);
    return vec4(col, 1.0);
}
