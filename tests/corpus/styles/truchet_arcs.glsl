#version 450
// Truchet tiles: a cell hash chooses the tile's orientation, two quarter-circle arcs per cell drawn with smoothstep

float hash(vec2 c)
{
    return fract(sin(dot(c, vec2(12.9898, 78.233))) * 43758.5453);
}

vec3 shade(vec2 p)
{
    vec2 q = p / 8.0;
    vec2 cell = floor(q);
    vec2 f = fract(q);
    if (hash(cell) > 0.5) f.x = 1.0 - f.x;
    float d1 = abs(length(f) - 0.5);
    float d2 = abs(length(f - 1.0) - 0.5);
    float d = min(d1, d2);
    float line = 1.0 - smoothstep(0.08, 0.12, d);
    return mix(vec3(0.95, 0.92, 0.85), vec3(0.1, 0.2, 0.35), line);
}
