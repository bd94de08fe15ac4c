#version 450
// graph paper: thin minor lines every 4 pixels and major lines every 20, by the distance to the nearest line

float gridLine(vec2 q, float spacing, float width)
{
    vec2 g = abs(fract(q / spacing - 0.5) - 0.5) * spacing;
    float d = min(g.x, g.y);
    return 1.0 - smoothstep(0.0, width, d);
}

vec3 shade(vec2 p)
{
    float minor = gridLine(p, 4.0, 0.5);
    float major = gridLine(p, 20.0, 1.2);
    vec3 col = vec3(0.98, 0.97, 0.92);
    col = mix(col, vec3(0.6, 0.75, 0.9), minor);
    col = mix(col, vec3(0.2, 0.35, 0.7), major);
    return col;
}
