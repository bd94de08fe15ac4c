#version 450
// brick-wall procedural pattern via floor/mod with row offset and mortar

const vec2 BRICK = vec2(0.25, 0.1);
const float MORTAR = 0.08;

vec3 shade(vec2 p)
{
    vec2 q = p / BRICK;
    float row = floor(q.y);
    q.x += mod(row, 2.0) * 0.5;
    vec2 cell = floor(q);
    vec2 f = q - cell;
    float bx = step(MORTAR, f.x) * step(f.x, 1.0 - MORTAR);
    float by = step(MORTAR * 2.0, f.y) * step(f.y, 1.0 - MORTAR * 2.0);
    float tint = fract(sin(dot(cell, vec2(12.7, 74.1))) * 4375.5) * 0.2;
    vec3 brick = vec3(0.6 + tint, 0.25, 0.15);
    return mix(vec3(0.75, 0.72, 0.68), brick, bx * by);
}
