#version 450
// single if/else with computations in both arms

vec3 shade(vec2 p)
{
    vec3 col;
    float d = length(p - vec2(0.5));
    if (d < 0.3) {
        float k = 1.0 - d / 0.3;
        col = vec3(1.0, 0.6, 0.2) * k;
    } else {
        float k = exp(-(d - 0.3) * 6.0);
        col = vec3(0.1, 0.2, 0.5) * k;
    }
    return col;
}
