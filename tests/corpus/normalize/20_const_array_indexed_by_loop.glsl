#version 450
// const arrays (global and local) indexed by a constant-bound loop counter

const vec2 CENTERS[4] = vec2[4](vec2(0.2, 0.3), vec2(0.7, 0.2),
                                vec2(0.5, 0.8), vec2(0.85, 0.65));

vec3 shade(vec2 p)
{
    const float RADII[4] = float[4](0.10, 0.15, 0.12, 0.08);
    vec3 col = vec3(0.05);
    for (int i = 0; i < 4; ++i) {
        float d = length(p - CENTERS[i]) - RADII[i];
        float k = 1.0 - smoothstep(0.0, 0.01, d);
        col = mix(col, vec3(float(i) / 3.0, 0.5, 1.0 - float(i) / 3.0), k);
    }
    return col;
}
