#version 450
// bricks with integer rows: the row's parity by % shifts the course, smoothstep mortar, a per-brick tint by a sin hash

const vec2 BRICK = vec2(12.0, 5.0);

vec3 shade(vec2 p)
{
    vec2 q = p / BRICK;
    int row = int(floor(q.y));
    if (row % 2 == 1) q.x += 0.5;
    ivec2 id = ivec2(floor(q.x), row);
    vec2 f = fract(q);
    vec2 edge = min(f, 1.0 - f) * BRICK;
    float mortar = smoothstep(0.4, 0.9, min(edge.x, edge.y));
    float tint = fract(sin(float(id.x) * 12.9898 + float(id.y) * 78.233) * 43758.5453);
    vec3 brick = vec3(0.55, 0.22, 0.12) * (0.8 + 0.4 * tint);
    return mix(vec3(0.7, 0.68, 0.62), brick, mortar);
}
