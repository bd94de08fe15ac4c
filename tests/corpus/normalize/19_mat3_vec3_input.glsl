#version 450
// mat3 times vec3 with a vec3 input and a vec2 result

vec2 shade(vec3 p)
{
    mat3 m = mat3(0.00,  0.80,  0.60,
                 -0.80,  0.36, -0.48,
                 -0.60, -0.48,  0.64);
    vec3 q = m * p;
    vec3 r = m * (q * 2.0) + vec3(0.1, 0.2, 0.3);
    float a = dot(normalize(r + 1e-3), vec3(0.577));
    return vec2(a, length(q - r) * 0.25);
}
