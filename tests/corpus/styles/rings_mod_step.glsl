#version 450
// target rings: mod of the distance from an off-centre point against a width, with alternating colours by the ring index

vec3 shade(vec2 p)
{
    float r = length(p - vec2(80.0, 60.0));
    float width = 3.0;
    float ring = floor(r / width);
    float inRing = step(0.5 * width, mod(r, width));
    vec3 a = mod(ring, 4.0) < 2.0 ? vec3(0.9, 0.2, 0.2) : vec3(0.2, 0.3, 0.9);
    return mix(vec3(0.97), a, inRing);
}
