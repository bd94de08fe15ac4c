#version 450
// demoscene plasma: a sum of four sines of position and radius, mapped through a cosine palette

vec3 shade(vec2 p)
{
    vec2 q = p / 6.0;
    float v = sin(q.x) + sin(q.y * 1.3 + 0.5);
    v += sin((q.x + q.y) * 0.7);
    v += sin(length(q - vec2(20.0, 13.0)) * 1.5);
    return 0.5 + 0.5 * cos(3.14159 * v + vec3(0.0, 2.0, 4.0));
}
