#version 450
// concentric rings procedural pattern via length/sin

vec3 shade(vec2 p)
{
    float r = length(p - vec2(0.5));
    float rings = 0.5 + 0.5 * sin(r * 60.0);
    rings = smoothstep(0.3, 0.7, rings);
    vec3 wood = mix(vec3(0.45, 0.25, 0.1), vec3(0.8, 0.55, 0.3), rings);
    return wood * (1.0 - 0.4 * r);
}
