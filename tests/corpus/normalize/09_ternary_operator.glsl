#version 450
// ?: conditional expressions, scalar and vector, including a nested one

vec3 shade(vec2 p)
{
    float s = p.x > p.y ? p.x - p.y : p.y - p.x;
    float band = s < 0.1 ? 1.0 : (s < 0.3 ? 0.5 : 0.0);
    vec3 base = p.x + p.y > 1.0 ? vec3(0.9, 0.4, 0.1) : vec3(0.1, 0.4, 0.9);
    return base * (0.5 + 0.5 * band);
}
